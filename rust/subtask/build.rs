//! Its tests and examples find libsubtask.so where subtask-sys linked it (an rpath).
fn main() {
    if let Ok(dir) = std::env::var("DEP_SUBTASK_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir);
    }
}
