#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| imoabc_fuzz::geometry_inputs::polygon_json(data));
