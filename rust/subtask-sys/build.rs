//! Links libsubtask.so from the CMake build: SUBTASK_BUILD_DIR (default: ../../build, the
//! repository's build/), its lib/ folder. Tells dependents that folder (DEP_SUBTASK_LIB_DIR) so
//! their tests and examples can find the library at run time.
use std::env;
use std::path::PathBuf;

fn main() {
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let build = env::var("SUBTASK_BUILD_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| manifest.join("../../build"));
    let lib = build.join("lib");
    if !lib.join("libsubtask.so").exists() {
        panic!(
            "{} has no libsubtask.so: build the C++ first (scripts/build.sh) or set SUBTASK_BUILD_DIR",
            lib.display()
        );
    }
    println!("cargo:rustc-link-search=native={}", lib.display());
    println!("cargo:rustc-link-lib=dylib=subtask");
    println!("cargo:lib_dir={}", lib.display());
    println!("cargo:rerun-if-env-changed=SUBTASK_BUILD_DIR");
    println!("cargo:rerun-if-changed={}", lib.join("libsubtask.so").display());
}
