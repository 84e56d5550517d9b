//! Prints the operation counts of every generated function of a URDF.
//! `cargo run --release -p kinodyn-codegen --example counts -- robots/ur5.urdf tool0`
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::stats::OpCount;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = kinodyn_model::Model::from_urdf_file(&args[1]).unwrap();
    let t = std::time::Instant::now();
    let f = Functions::build(&model, &args[2], &Kind::ALL).unwrap();
    println!("built in {:?}, {} nodes", t.elapsed(), f.graph.len());
    for func in &f.functions {
        println!("{:20} {}", func.name, OpCount::of(&f.graph, &func.roots()));
    }
}
