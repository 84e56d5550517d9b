//! Arbitrary robot, link and joint names and source path → the generated
//! file holds no code but the generator's (see `kinodyn_fuzz::names`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        kinodyn_fuzz::names(text);
    }
});
