//! `cargo xtask serve`: set up, build the app with trunk, and serve `dist/` on loopback.

use crate::run::root;

/// Build and serve until interrupted.
pub fn serve(port: u16) -> Result<(), String> {
    let tc = crate::setup::setup()?;
    crate::run::trunk_build(&tc)?;
    let server = crate::static_server::start(&root().join("dist"), port, "/")?;
    println!("\nPlinth is served at {}  (Ctrl-C to stop)", server.url);
    loop {
        std::thread::park();
    }
}
