//! The `plinth` command line, in-process: random commands and flags (nasty values included) over
//! mutated cases given on standard input. Its promises: no panic, an exit code of 0, 1 or 2, no
//! NaN or infinity in what it prints, every message in words.

use crate::mutate;
use crate::oracle::{jargon_in, Failure, Verdict};
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};

const COMMANDS: [&str; 7] = [
    "solve",
    "amplitudes",
    "report",
    "sweep",
    "presets",
    "preset",
    "frobnicate",
];

const NASTY: [&str; 20] = [
    "0",
    "-1",
    "1",
    "7",
    "2.5",
    "1e3",
    "1000000",
    "1000001",
    "18446744073709551615",
    "1000000000000",
    "NaN",
    "inf",
    "",
    "1e300",
    "1e-300",
    "0.2",
    "soil.shear_modulus",
    "soil..shear_modulus",
    "units[0][mass]",
    "1,2,3",
];

const PARAMS: [&str; 9] = [
    "soil.shear_modulus",
    "soil.poisson_ratio",
    "block.length",
    "units[0].mass",
    "loads[0].law.table.period_s",
    "piles.layout.rows",
    "stiffness[0][0]",
    "soil..shear_modulus",
    "units[0][mass]",
];

fn values_list(rng: &mut Xoshiro256PlusPlus) -> String {
    let n = if rng.random_bool(0.02) {
        1001
    } else {
        rng.random_range(0..5)
    };
    let pool = [
        "5e7", "1e8", "0", "-1", "1e308", "1e-300", "2", "3.5", "x", "1e400",
    ];
    (0..n)
        .map(|_| pool[rng.random_range(0..pool.len())])
        .collect::<Vec<_>>()
        .join(",")
}

/// The command line of seed `seed` and the case given on its standard input.
pub fn command_line(seed: u64) -> (Vec<String>, String) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0x00c1_1c11);
    let command = COMMANDS[rng.random_range(0..COMMANDS.len())];
    let mut args = vec![command.to_string()];
    match command {
        "preset" => args.push(
            ["paper-piles", "paper-3dof", "no-such-case"][rng.random_range(0..3)].to_string(),
        ),
        "presets" | "frobnicate" => {}
        _ => args.push("-".into()),
    }
    if command == "sweep" && rng.random_bool(0.9) {
        args.push("--param".into());
        args.push(PARAMS[rng.random_range(0..PARAMS.len())].into());
        args.push("--values".into());
        args.push(values_list(&mut rng));
    }
    for _ in 0..rng.random_range(0..4) {
        // The CLI's own flags, and one it does not have (one draw in eight).
        let flags = plinth_cli::flags::FLAGS;
        let i = rng.random_range(0..=flags.len());
        let flag = flags.get(i).copied().unwrap_or("--unknown");
        // The time-integration cross-check is slow: rarely.
        if flag == "--verify" && !rng.random_bool(0.15) {
            continue;
        }
        args.push(flag.into());
        if flag != "--verify" && rng.random_bool(0.95) {
            args.push(NASTY[rng.random_range(0..NASTY.len())].into());
        }
    }
    (args, mutate::case(seed).text)
}

/// Whether `out` prints a NaN or an infinity as a number.
fn prints_non_finite(out: &str) -> Option<&str> {
    out.split(|c: char| !(c.is_ascii_alphanumeric()))
        .find(|w| matches!(*w, "NaN" | "nan" | "inf" | "Infinity"))
}

/// Run the command line of seed `seed` and judge it; returns the verdict and the command line.
pub fn check(seed: u64) -> (Verdict, String) {
    let (args, case) = command_line(seed);
    let shown = format!("plinth {}  <<< {}", args.join(" "), case);
    let outcome = plinth_cli::run(&args, &mut case.as_bytes());
    if outcome.code > 2 {
        return (
            Verdict::Failed(Failure::Unclear(format!("exit code {}", outcome.code))),
            shown,
        );
    }
    if let Some(w) = prints_non_finite(&outcome.stdout) {
        return (
            Verdict::Failed(Failure::NonFinite(format!("standard output prints `{w}`"))),
            shown,
        );
    }
    // Messages: the lines before the usage text.
    for line in outcome
        .stderr
        .lines()
        .take_while(|l| !l.starts_with("usage:"))
    {
        if let Some(why) = jargon_in(line) {
            return (
                Verdict::Failed(Failure::Unclear(format!("{why}: {line}"))),
                shown,
            );
        }
    }
    let verdict = if outcome.code == 0 {
        Verdict::Solved
    } else {
        Verdict::Refused(
            outcome
                .stderr
                .lines()
                .next()
                .unwrap_or_default()
                .to_string(),
        )
    };
    (verdict, shown)
}
