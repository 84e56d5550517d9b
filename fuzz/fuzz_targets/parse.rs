//! URDF bytes → Model (+ queries and the reference). Fast: most executions.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Some(model) = kinodyn_fuzz::parse(text) {
        kinodyn_fuzz::reference(&model);
    }
});
