//! `cargo run -p kinodyn-codegen --example gen -- URDF EE NAME > out.rs`
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let model = kinodyn_model::Model::from_urdf_file(&a[1]).unwrap();
    let code = kinodyn_codegen::robot::generate(
        &model,
        &kinodyn_codegen::robot::RobotSpec::new(&a[3], &a[2]),
        &kinodyn_codegen::robot::UrdfEmbed::Inline(std::fs::read_to_string(&a[1]).unwrap()),
    )
    .unwrap();
    print!("{}", code.to_file(&a[3]));
}
