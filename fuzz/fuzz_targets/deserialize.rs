//! Random buffers for fmi2DeSerializeFMUstate, raw or behind a valid header and checksum (see
//! tests/fuzz_driver/mod.rs).
#![no_main]

#[path = "../../tests/fuzz_driver/mod.rs"]
mod driver;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    driver::deserialize(data);
});
