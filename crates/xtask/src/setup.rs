//! Idempotent toolchain setup for wasm builds, following `docs/setup.md` (§2 decision logic).
//!
//! Route (i): the active toolchain already has a working wasm32 std — use it.
//! Route (ii): Debian with apt, as root — install Debian's `rustc-web` and `rust-web-src`, link them
//! as the rustup toolchain `debweb`, build the wasm32 std once from the shipped sources (offline),
//! and run every wasm command with `RUSTUP_TOOLCHAIN=debweb`.
//! Elsewhere: `rustup target add wasm32-unknown-unknown` under a timeout.
//! `PLINTH_WASM_ROUTE=rustup|debian` forces a route.
//!
//! Then the tools: `wasm-bindgen-cli` (same version as Cargo.lock's `=`-pinned wasm-bindgen),
//! `trunk`, `wasm-pack`, `wasm-opt` (binaryen 132 from npm, never Debian's broken 108), Chromium and
//! chromedriver. A second run only probes (a few seconds).

use crate::run::{root, step};
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// trunk version verified with the Debian 1.96 compiler (0.22 needs rustc ≥ 1.96.1).
const TRUNK_VERSION: &str = "0.21.14";
/// wasm-pack version verified in docs/setup.md §5.
const WASM_PACK_VERSION: &str = "0.15.1";
/// binaryen from npm; Trunk.toml pins `wasm_opt = "version_132"` to match.
const BINARYEN_NPM: &str = "binaryen@132.0.0";
const WASM_OPT_VERSION: &str = "version 132";
/// axe-core from npm: the accessibility checker the end-to-end tests run inside the page (a
/// script file, read from disk and injected: no network at test time).
const AXE_NPM: &str = "axe-core@4.10.3";
const AXE_VERSION: &str = "4.10.3";
/// Debian packages of route (ii); `rust-web-clippy` lets CI lint the web crate for wasm32.
const DEBIAN_RUST_PACKAGES: &[&str] = &[
    "rustc-web",
    "cargo-web",
    "rust-web-src",
    "rust-web-llvm",
    "rust-web-clippy",
    "lld-22",
];
/// Bump when the std build flags below change: forces a rebuild of the wasm32 std.
const STD_RECIPE_VERSION: &str = "plinth-std-recipe-3";
const DEBIAN_TOOLCHAIN: &str = "debweb";

/// What later steps need to know about the machine.
pub struct Toolchain {
    /// PATH for child processes: our tools first, then cargo's bin dir, then the inherited PATH.
    pub path: OsString,
    /// `Some("debweb")` when wasm builds use Debian's compiler (route ii).
    pub wasm_toolchain: Option<String>,
    /// Whether clippy is available for the wasm toolchain.
    pub wasm_clippy: bool,
    /// Chromium binary for the end-to-end tests.
    pub chromium: PathBuf,
    /// chromedriver binary.
    pub chromedriver: PathBuf,
    /// axe-core's browser script (`axe.min.js`) for the accessibility check.
    pub axe_js: PathBuf,
}

/// Install or verify everything; cheap when all is in place.
pub fn setup() -> Result<Toolchain, String> {
    let start = Instant::now();
    step("setup: toolchain for wasm builds");
    let tools_dir = root().join("target").join("plinth-tools");
    std::fs::create_dir_all(&tools_dir)
        .map_err(|e| format!("cannot create {}: {e}", tools_dir.display()))?;
    let path = tool_path(&tools_dir);

    let wasm_toolchain = wasm_std(&path, &tools_dir)?;
    let wasm_clippy = match &wasm_toolchain {
        Some(tc) => succeeds(
            Command::new("cargo")
                .env("RUSTUP_TOOLCHAIN", tc)
                .args(["clippy", "-V"]),
        ),
        None => true,
    };
    let lock_version = locked_version("wasm-bindgen")?;
    ensure_cargo_tool(
        &path,
        "wasm-bindgen",
        &format!("wasm-bindgen {lock_version}"),
        &["install", "wasm-bindgen-cli", "--version", &lock_version],
    )?;
    ensure_cargo_tool(
        &path,
        "trunk",
        &format!("trunk {TRUNK_VERSION}"),
        &["install", "trunk", "--version", TRUNK_VERSION, "--locked"],
    )?;
    ensure_cargo_tool(
        &path,
        "wasm-pack",
        &format!("wasm-pack {WASM_PACK_VERSION}"),
        &[
            "install",
            "wasm-pack",
            "--version",
            WASM_PACK_VERSION,
            "--locked",
        ],
    )?;
    ensure_wasm_opt(&path, &tools_dir)?;
    let axe_js = ensure_axe(&path, &tools_dir)?;
    let (chromium, chromedriver) = ensure_browser(&path)?;

    println!("    fetching crates (cargo fetch --locked; trunk builds offline)");
    let fetched = Command::new("cargo")
        .current_dir(root())
        .env("PATH", &path)
        .args(["fetch", "--locked", "--quiet"])
        .status()
        .map_err(|e| format!("cargo fetch: {e}"))?;
    if !fetched.success() {
        return Err("cargo fetch --locked failed: is the crates registry reachable?".into());
    }
    println!(
        "    setup done in {:.1} s (wasm toolchain: {})",
        start.elapsed().as_secs_f64(),
        wasm_toolchain.as_deref().unwrap_or("active")
    );
    Ok(Toolchain {
        path,
        wasm_toolchain,
        wasm_clippy,
        chromium,
        chromedriver,
        axe_js,
    })
}

/// `npm install PACKAGE` into `tools_dir` (quietly); whether npm says it worked.
fn npm_install(path: &OsString, tools_dir: &Path, package: &str) -> bool {
    Command::new("npm")
        .env("PATH", path)
        .arg("install")
        .arg("--prefix")
        .arg(tools_dir)
        .args([package, "--no-audit", "--no-fund", "--silent"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

/// axe-core into target/plinth-tools beside binaryen (npm, which `ensure_wasm_opt` provides).
fn ensure_axe(path: &OsString, tools_dir: &Path) -> Result<PathBuf, String> {
    let dir = tools_dir.join("node_modules").join("axe-core");
    let script = dir.join("axe.min.js");
    let installed = || {
        std::fs::read_to_string(dir.join("package.json"))
            .is_ok_and(|p| p.contains(&format!("\"version\": \"{AXE_VERSION}\"")))
            && script.is_file()
    };
    if installed() {
        println!("    axe-core: {AXE_VERSION}");
        return Ok(script);
    }
    println!(
        "    axe-core: npm install {AXE_NPM} (into {})",
        tools_dir.display()
    );
    let ok = npm_install(path, tools_dir, AXE_NPM);
    if ok && installed() {
        Ok(script)
    } else {
        Err(format!(
            "could not install {AXE_NPM} from npm (for the accessibility check)"
        ))
    }
}

fn tool_path(tools_dir: &Path) -> OsString {
    let mut dirs = vec![tools_dir.join("node_modules").join(".bin")];
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    if let Some(home) = cargo_home {
        dirs.push(home.join("bin"));
    }
    if let Some(inherited) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&inherited));
    }
    std::env::join_paths(dirs).expect("PATH entries contain no separator")
}

/// Decide the route and make sure a wasm32 std works; returns the toolchain to use for wasm.
fn wasm_std(path: &OsString, tools_dir: &Path) -> Result<Option<String>, String> {
    if probe_wasm_std(path, tools_dir, None) {
        println!("    wasm32 std: the active toolchain has one (route i)");
        return Ok(None);
    }
    let forced = std::env::var("PLINTH_WASM_ROUTE").ok();
    let debian = Path::new("/etc/debian_version").exists() && on_path(path, "apt-get") && is_root();
    match forced.as_deref() {
        Some("debian") => debian_route(path, tools_dir).map(Some),
        Some("rustup") => rustup_route(path, tools_dir).map(|()| None),
        Some(other) => Err(format!(
            "PLINTH_WASM_ROUTE=`{other}` is not a route: use `rustup` or `debian`"
        )),
        None if debian => debian_route(path, tools_dir).map(Some),
        None => rustup_route(path, tools_dir).map(|()| None),
    }
}

/// docs/setup.md §2.1: compile a one-line crate for wasm32 to metadata (about 0.1 s, no network).
/// Writes to a real temporary file, never `/dev/null` (§8: rustc as root replaces it).
fn probe_wasm_std(path: &OsString, tools_dir: &Path, toolchain: Option<&str>) -> bool {
    let dir = tools_dir.join("probe");
    if std::fs::create_dir_all(&dir).is_err() {
        return false;
    }
    let src = dir.join("p.rs");
    if std::fs::write(&src, "pub fn f() -> String { format!(\"{}\", 1) }\n").is_err() {
        return false;
    }
    let mut cmd = Command::new("rustc");
    cmd.env("PATH", path)
        .args(["--edition", "2021", "--target", "wasm32-unknown-unknown"])
        .args(["--crate-type", "rlib", "--emit=metadata", "-o"])
        .arg(dir.join("p.rmeta"))
        .arg(&src);
    if let Some(tc) = toolchain {
        cmd.env("RUSTUP_TOOLCHAIN", tc);
    }
    succeeds(&mut cmd)
}

fn rustup_route(path: &OsString, tools_dir: &Path) -> Result<(), String> {
    println!("    wasm32 std missing: `rustup target add wasm32-unknown-unknown` (180 s timeout)");
    let added = Command::new("timeout")
        .env("PATH", path)
        .args(["180", "rustup", "target", "add", "wasm32-unknown-unknown"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    if added && probe_wasm_std(path, tools_dir, None) {
        return Ok(());
    }
    Err("no wasm32 std: `rustup target add wasm32-unknown-unknown` failed or timed out, and this \
         is not a Debian machine where setup can build one (apt-get as root). Install the \
         wasm32-unknown-unknown target for your toolchain, or set PLINTH_WASM_ROUTE=debian on Debian."
        .into())
}

fn debian_route(path: &OsString, tools_dir: &Path) -> Result<String, String> {
    println!("    wasm32 std missing for the active toolchain: Debian route (rustc-web + self-built std)");
    apt_install(path, DEBIAN_RUST_PACKAGES)?;
    let web = dpkg_version("rustc-web");
    let src = dpkg_version("rust-web-src");
    if web != src {
        return Err(format!(
            "rustc-web ({}) and rust-web-src ({}) have different versions: run `apt-get install -y rustc-web rust-web-src` to align them",
            web.unwrap_or_default(),
            src.unwrap_or_default()
        ));
    }
    let listed = output(
        Command::new("rustup")
            .env("PATH", path)
            .args(["toolchain", "list"]),
    )
    .unwrap_or_default();
    if !listed
        .lines()
        .any(|l| l.split_whitespace().next() == Some(DEBIAN_TOOLCHAIN))
    {
        println!("    rustup toolchain link {DEBIAN_TOOLCHAIN} /usr");
        let linked = Command::new("rustup")
            .env("PATH", path)
            .args(["toolchain", "link", DEBIAN_TOOLCHAIN, "/usr"])
            .status()
            .map(|s| s.success())
            .unwrap_or(false);
        if !linked {
            return Err("`rustup toolchain link debweb /usr` failed".into());
        }
    }
    let rustc = || {
        let mut c = Command::new("rustc");
        c.env("PATH", path)
            .env("RUSTUP_TOOLCHAIN", DEBIAN_TOOLCHAIN);
        c
    };
    let version = output(rustc().arg("-vV")).ok_or("`rustc +debweb -vV` failed")?;
    let dest = PathBuf::from(
        output(rustc().args([
            "--print",
            "target-libdir",
            "--target",
            "wasm32-unknown-unknown",
        ]))
        .ok_or("`rustc +debweb --print target-libdir` failed")?
        .trim(),
    );
    let stamp_path = dest.with_file_name(".plinth-stamp");
    let stamp = format!(
        "{version}\nrustc-web {}\nrust-web-src {}\n{STD_RECIPE_VERSION}\n",
        web.unwrap_or_default(),
        src.unwrap_or_default()
    );
    let stamp_ok = std::fs::read_to_string(&stamp_path).ok().as_deref() == Some(stamp.as_str());
    if stamp_ok && probe_wasm_std(path, tools_dir, Some(DEBIAN_TOOLCHAIN)) {
        println!(
            "    wasm32 std for rustc-web: in place ({})",
            dest.display()
        );
        return Ok(DEBIAN_TOOLCHAIN.into());
    }
    build_debian_std(path, tools_dir, &dest)?;
    std::fs::write(&stamp_path, stamp)
        .map_err(|e| format!("cannot write {}: {e}", stamp_path.display()))?;
    // cargo does not fingerprint the sysroot: drop wasm artifacts built against an older std.
    for stale in ["wasm32-unknown-unknown", "wasm-bindgen", "wasm-opt"] {
        let _ = std::fs::remove_dir_all(root().join("target").join(stale));
    }
    if !probe_wasm_std(path, tools_dir, Some(DEBIAN_TOOLCHAIN)) {
        return Err("the freshly built wasm32 std does not compile a probe crate".into());
    }
    Ok(DEBIAN_TOOLCHAIN.into())
}

/// docs/setup.md §3.2–3.3: a dependency-free builder crate with `-Zbuild-std`, offline, std's own
/// dependencies taken from the `vendor/` directory that rust-web-src ships; then swap the result in.
fn build_debian_std(path: &OsString, tools_dir: &Path, dest: &Path) -> Result<(), String> {
    println!("    building the wasm32 std from /usr/lib/rustlib/src (once; about a minute)");
    let start = Instant::now();
    let builder = tools_dir.join("sysroot-builder");
    let _ = std::fs::remove_dir_all(&builder);
    std::fs::create_dir_all(builder.join("src")).map_err(|e| e.to_string())?;
    std::fs::write(builder.join("src").join("lib.rs"), "").map_err(|e| e.to_string())?;
    std::fs::write(
        builder.join("Cargo.toml"),
        r#"[package]
name = "sysroot-builder"
version = "0.0.0"
edition = "2021"

[workspace]

# Size-optimised: the page's wasm links std by LTO and is built at opt-level "z" (Cargo.toml's
# wasm-release profile; 5 KB of its gzipped size); compiler_builtins (libm, memcpy) and the
# allocator stay at 3, they are on every edit's path.
[profile.release]
opt-level = "z"
codegen-units = 1
debug = 0
debug-assertions = false
overflow-checks = false
panic = "abort"
lto = false
incremental = false

[profile.release.package.compiler_builtins]
codegen-units = 10000
opt-level = 3

[profile.release.package.dlmalloc]
opt-level = 3
"#,
    )
    .map_err(|e| e.to_string())?;
    let sysroot = output(
        Command::new("rustc")
            .env("PATH", path)
            .env("RUSTUP_TOOLCHAIN", DEBIAN_TOOLCHAIN)
            .args(["--print", "sysroot"]),
    )
    .ok_or("`rustc +debweb --print sysroot` failed")?;
    let library = PathBuf::from(sysroot.trim()).join("lib/rustlib/src/rust/library");
    if !library.join("vendor").is_dir() {
        return Err(format!(
            "{} has no vendor/ directory: is rust-web-src installed?",
            library.display()
        ));
    }
    let status = Command::new("cargo")
        .current_dir(&builder)
        .env("PATH", path)
        .env("RUSTUP_TOOLCHAIN", DEBIAN_TOOLCHAIN)
        .env("RUSTC_BOOTSTRAP", "1")
        .env_remove("CARGO_TARGET_DIR")
        .args(["build", "--release", "--offline", "--target", "wasm32-unknown-unknown"])
        .args(["-Zno-embed-metadata", "-Zbuild-std=std,panic_abort,panic_unwind,proc_macro,test"])
        // std's own size-first code paths (smaller sorts, formatting and collections; the
        // page's download, BENCHMARKS.md "Page size").
        .arg("-Zbuild-std-features=optimize_for_size")
        .arg("--config")
        .arg("source.crates-io.replace-with='rust-src-vendor'")
        .arg("--config")
        .arg(format!(
            "source.rust-src-vendor.directory='{}'",
            library.join("vendor").display()
        ))
        .arg("--config")
        .arg(r#"target.wasm32-unknown-unknown.rustflags=["-Cembed-bitcode=yes","-Zforce-unstable-if-unmarked","-Zinline-mir"]"#)
        .status()
        .map_err(|e| format!("cargo (debweb) for the std build: {e}"))?;
    if !status.success() {
        return Err("building the wasm32 std failed (see the cargo output above); if it names a \
                    missing package, rust-web-src's vendor/ is pruned differently than docs/setup.md assumes"
            .into());
    }
    let deps = builder.join("target/wasm32-unknown-unknown/release/deps");
    let fresh = dest.with_extension("new");
    let _ = std::fs::remove_dir_all(&fresh);
    std::fs::create_dir_all(&fresh)
        .map_err(|e| format!("cannot create {}: {e}", fresh.display()))?;
    let mut copied = 0;
    for entry in std::fs::read_dir(&deps).map_err(|e| e.to_string())? {
        let entry = entry.map_err(|e| e.to_string())?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let wanted = (name.ends_with(".rlib") || name.ends_with(".rmeta"))
            && !name.starts_with("libsysroot_builder");
        if wanted {
            std::fs::copy(entry.path(), fresh.join(&name)).map_err(|e| e.to_string())?;
            copied += 1;
        }
    }
    // Replace the whole directory: two std builds in one directory give E0464.
    let old = dest.with_extension("old");
    let _ = std::fs::remove_dir_all(&old);
    if dest.exists() {
        std::fs::rename(dest, &old)
            .map_err(|e| format!("cannot move {} aside: {e}", dest.display()))?;
    }
    std::fs::rename(&fresh, dest).map_err(|e| format!("cannot install {}: {e}", dest.display()))?;
    let _ = std::fs::remove_dir_all(&old);
    println!(
        "    wasm32 std built: {copied} files in {} ({:.0} s)",
        dest.display(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Install a cargo-built tool unless `tool --version` already prints `want`.
fn ensure_cargo_tool(
    path: &OsString,
    tool: &str,
    want: &str,
    install: &[&str],
) -> Result<(), String> {
    let have = output(Command::new(tool).env("PATH", path).arg("--version")).unwrap_or_default();
    if have.trim().starts_with(want) {
        println!("    {tool}: {}", have.trim());
        return Ok(());
    }
    println!(
        "    {tool}: {} -> cargo {} (several minutes, once)",
        if have.is_empty() {
            "missing".to_string()
        } else {
            format!("found `{}`", have.trim())
        },
        install.join(" ")
    );
    let start = Instant::now();
    let status = Command::new("cargo")
        .env("PATH", path)
        .env_remove("CARGO_TARGET_DIR")
        .args(install)
        .status()
        .map_err(|e| format!("cargo install {tool}: {e}"))?;
    let have = output(Command::new(tool).env("PATH", path).arg("--version")).unwrap_or_default();
    if status.success() && have.trim().starts_with(want) {
        println!(
            "    {tool}: installed in {:.0} s",
            start.elapsed().as_secs_f64()
        );
        Ok(())
    } else {
        Err(format!(
            "could not install {tool} (`cargo {}`); after it, `{tool} --version` says `{}` instead of `{want}`",
            install.join(" "),
            have.trim()
        ))
    }
}

/// binaryen 132 from npm into target/plinth-tools (docs/setup.md §5); Debian's 108 breaks output.
fn ensure_wasm_opt(path: &OsString, tools_dir: &Path) -> Result<(), String> {
    let local = tools_dir.join("node_modules/.bin/wasm-opt");
    let version =
        || output(Command::new(&local).env("PATH", path).arg("--version")).unwrap_or_default();
    if version().contains(WASM_OPT_VERSION) {
        println!("    wasm-opt: {}", version().trim());
        return Ok(());
    }
    if !on_path(path, "npm") {
        println!("    npm missing: installing Debian's nodejs and npm");
        apt_install(path, &["nodejs", "npm"])?;
    }
    println!(
        "    wasm-opt: npm install {BINARYEN_NPM} (into {})",
        tools_dir.display()
    );
    let ok = npm_install(path, tools_dir, BINARYEN_NPM);
    if ok && version().contains(WASM_OPT_VERSION) {
        Ok(())
    } else {
        Err(format!(
            "could not install wasm-opt ({BINARYEN_NPM} from npm); it needs node and npm"
        ))
    }
}

/// Debian's chromium and chromium-driver (one source package, upgraded together).
fn ensure_browser(path: &OsString) -> Result<(PathBuf, PathBuf), String> {
    let find = |names: &[&str]| names.iter().find_map(|n| which(path, n));
    let mut chromium = find(&["chromium", "chromium-browser", "google-chrome"]);
    let mut driver = find(&["chromedriver"]);
    if chromium.is_none() || driver.is_none() {
        println!("    Chromium or chromedriver missing: apt-get install chromium chromium-driver");
        apt_install(path, &["chromium", "chromium-driver"])?;
        chromium = find(&["chromium"]);
        driver = find(&["chromedriver"]);
    }
    match (chromium, driver) {
        (Some(c), Some(d)) => {
            let v = output(Command::new(&d).arg("--version")).unwrap_or_default();
            println!(
                "    browser: {} with {}",
                c.display(),
                v.split(" (").next().unwrap_or("").trim()
            );
            Ok((c, d))
        }
        _ => Err(
            "Chromium and chromedriver are needed for the browser tests: install them \
                  (Debian: apt-get install chromium chromium-driver)"
                .into(),
        ),
    }
}

fn apt_install(path: &OsString, packages: &[&str]) -> Result<(), String> {
    let missing: Vec<&str> = packages
        .iter()
        .copied()
        .filter(|p| dpkg_version(p).is_none())
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    if !(on_path(path, "apt-get") && is_root()) {
        return Err(format!(
            "missing Debian packages {}: setup installs them only as root with apt-get",
            missing.join(" ")
        ));
    }
    println!("    apt-get install {}", missing.join(" "));
    let apt = |args: &[&str]| {
        Command::new("apt-get")
            .env("PATH", path)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .args(args)
            .stdout(Stdio::null())
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
    };
    // A new machine's package lists can be empty or old (docs/setup.md §3.1).
    if !apt(&["update", "-q"]) {
        return Err("apt-get update failed: are Debian's package servers reachable?".into());
    }
    let mut args = vec!["install", "-y", "-q", "--no-install-recommends"];
    args.extend(&missing);
    if !apt(&args) {
        return Err(format!("apt-get install {} failed", missing.join(" ")));
    }
    Ok(())
}

fn dpkg_version(package: &str) -> Option<String> {
    let out = output(Command::new("dpkg-query").args(["-W", "-f=${Status}|${Version}", package]))?;
    let (status, version) = out.split_once('|')?;
    status
        .ends_with("installed")
        .then(|| version.trim().to_string())
}

/// The version of `package` recorded in Cargo.lock.
fn locked_version(package: &str) -> Result<String, String> {
    let lock = std::fs::read_to_string(root().join("Cargo.lock"))
        .map_err(|e| format!("cannot read Cargo.lock: {e}"))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line == format!("name = \"{package}\"") {
            if let Some(v) = lines.next().and_then(|l| l.strip_prefix("version = \"")) {
                return Ok(v.trim_end_matches('"').to_string());
            }
        }
    }
    Err(format!("Cargo.lock has no package `{package}`"))
}

fn is_root() -> bool {
    output(Command::new("id").arg("-u")).is_some_and(|s| s.trim() == "0")
}

fn on_path(path: &OsString, program: &str) -> bool {
    which(path, program).is_some()
}

fn which(path: &OsString, program: &str) -> Option<PathBuf> {
    std::env::split_paths(path)
        .map(|d| d.join(program))
        .find(|p| p.is_file())
}

fn succeeds(cmd: &mut Command) -> bool {
    cmd.stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Standard output of a successful command.
fn output(cmd: &mut Command) -> Option<String> {
    let out = cmd.stderr(Stdio::null()).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}
