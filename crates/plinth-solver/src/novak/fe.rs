//! Novak's pile in soil that varies with depth (the parabolic profile, layers): the
//! finite-element solution of the pile's bending and axial equations with the local soil
//! reaction (docs/theory.md §2.3, §2.4), its mesh and its size limits.

use super::*;

/// 4-point Gauss–Legendre abscissae on [0, 1] and weights, from the closed form on [−1, 1]:
/// `x = ±√(3/7 ∓ (2/7)√(6/5))`, `w = (18 ± √30)/36` (A&S Table 25.4).
pub(super) fn gauss4() -> [(f64, f64); 4] {
    let inner = (3.0 / 7.0 - 2.0 / 7.0 * (6.0_f64 / 5.0).sqrt()).sqrt();
    let outer = (3.0 / 7.0 + 2.0 / 7.0 * (6.0_f64 / 5.0).sqrt()).sqrt();
    let w_inner = (18.0 + 30.0_f64.sqrt()) / 36.0;
    let w_outer = (18.0 - 30.0_f64.sqrt()) / 36.0;
    let map = |x: f64, w: f64| (0.5 * (1.0 + x), 0.5 * w);
    [
        map(-outer, w_outer),
        map(-inner, w_inner),
        map(inner, w_inner),
        map(outer, w_outer),
    ]
}

type C2 = [[Complex64; 2]; 2];

/// Most nodes of one pile's finite-element mesh. Measured (release build, this machine): an
/// element costs about 3.5 µs (16 plane-strain reactions), so 100 000 nodes take 0.35 s; a
/// parabolic profile reaches it at about L/r0 = 50 000 (elements of 0.5 r0), far beyond real
/// piles (L/r0 up to a few hundred). It was 2 000 000 (L/r0 = 9e5 took 4 s per pile).
pub const FE_MAX_NODES: usize = 100_000;

/// Most finite elements of all the pile solves of one case together (the reference constants of
/// every distinct pile, and for frequency-dependent impedances every distinct pile at every
/// harmonic): 1 000 000 elements take about 3.5 s on this machine (3.5 µs each, above).
pub const FE_MAX_TOTAL_ELEMENTS: usize = 1_000_000;

/// Finite elements of the mesh [`head_impedances`] uses for `pile` at `a0` (0 for the
/// homogeneous profile, which is solved in closed form).
pub fn fe_elements(pile: &PileSoil, a0: f64) -> Result<usize, ReactionError> {
    match pile.profile {
        Profile::Homogeneous => Ok(0),
        Profile::Parabolic | Profile::Layered(_) => {
            pile.check()?;
            check_a0(a0)?;
            Ok(fe_nodes(pile, a0, FE_MAX_ELEMENT_R0)?.len() - 1)
        }
    }
}

/// The nodes of the finite-element mesh (in radii from the head), at most [`FE_MAX_NODES`].
fn fe_nodes(pile: &PileSoil, a0: f64, max_element: f64) -> Result<Vec<f64>, ReactionError> {
    let len = pile.slenderness;
    // Element size from the largest wavenumber along the pile: at the tip, where G is largest,
    // for the parabolic profile; the largest of the layers' for a layered one.
    let wavenumber_at = |zeta: f64| -> Result<f64, ReactionError> {
        let soil = pile.profile.local(pile, zeta, len);
        let r = plane_strain::reactions(
            a0 * soil.frequency_factor,
            soil.poisson_ratio,
            soil.damping_ratio,
        )?;
        let [ku, kw, kt] = pile.winkler(a0, soil.modulus, &r);
        Ok(ku
            .norm()
            .sqrt()
            .sqrt()
            .max(kw.norm().sqrt())
            .max(kt.norm().sqrt()))
    };
    let interfaces = pile.profile.interfaces(len);
    let mut wavenumber = wavenumber_at(len)?;
    for (i, &bottom) in interfaces.iter().enumerate() {
        let top = if i == 0 { 0.0 } else { interfaces[i - 1] };
        wavenumber = wavenumber.max(wavenumber_at(0.5 * (top + bottom))?);
    }
    let h_max = max_element.min(0.3 / wavenumber.max(1e-12));
    let (h_min, growth) = match pile.profile {
        Profile::Homogeneous | Profile::Layered(_) => (h_max, 0.0),
        Profile::Parabolic => (h_max.min(0.02), 0.1),
    };
    // Nodes on every interface and at the tip; between them elements of at most h, the last
    // one of a stretch taking up a remainder below 1.5 h.
    let mut nodes = vec![0.0];
    for end in interfaces.into_iter().chain([len]) {
        while *nodes.last().unwrap_or(&end) < end {
            let s = *nodes.last().unwrap_or(&end);
            let h = (h_min + growth * s).min(h_max);
            let next = if s + 1.5 * h >= end { end } else { s + h };
            nodes.push(next);
            if nodes.len() > FE_MAX_NODES {
                return Err(invalid(format!(
                    "the pile needs more than {FE_MAX_NODES} finite elements (its slenderness L/r0 is {}); at most about 50 000 is supported",
                    crate::number::short(len)
                )));
            }
        }
    }
    Ok(nodes)
}

pub(super) fn fe(
    pile: &PileSoil,
    a0: f64,
    max_element: f64,
) -> Result<HeadImpedances, ReactionError> {
    fe_with(pile, a0, max_element, true)
}

/// Chebyshev nodes of the parabolic profile's reaction table ([`ReactionTable`]) over a range
/// of 40 in a0. With 40 the table agrees with the direct evaluation to 1e-10 of each reaction
/// or better over that range (a pile's mesh spans a0 to about 12 a0 at L/r0 = 30, 29 a0 at
/// L/r0 = 1000), tested below; a wider table has proportionally more ([`table_nodes`]).
const TABLE_NODES: usize = 40;

/// The width in `ln a0` of the steps the tables' ends are rounded to ([`shared_table`]): an
/// octave, so the harmonics of one load (a0 at 1×, 2×, … 72× the fundamental's) share about
/// seven tables instead of filling one each.
const TABLE_STEP: f64 = std::f64::consts::LN_2;

/// Most tables kept ([`shared_table`]); past it the kept ones are dropped.
const TABLES_KEPT: usize = 64;

/// Nodes of a table over a range of `width` in `ln a0`: [`TABLE_NODES`] per `ln 40`.
fn table_nodes(width: f64) -> usize {
    ((TABLE_NODES as f64 * width / 40f64.ln()).ceil() as usize).max(TABLE_NODES / 2)
}

/// The tables filled so far, by (ν, D, first step, steps): a table is a function of its key
/// alone, so taking a kept one gives the numbers that filling it again would.
type KeptTables = Vec<((u64, u64, i64, i64), std::rc::Rc<ReactionTable>)>;

std::thread_local! {
    static TABLES: std::cell::RefCell<KeptTables> = const { std::cell::RefCell::new(Vec::new()) };
}

/// A table covering `a_min … a_max` whose ends are whole [`TABLE_STEP`]s of `ln a0` (so it
/// depends on the range's steps only, not on its exact ends), kept for the next range in the
/// same steps: the parabolic profile at every load harmonic filled a table of 40 Hankel
/// evaluations per harmonic, 44 % of its analysis (BENCHMARKS.md, "Piles in their soil").
fn shared_table(
    a_min: f64,
    a_max: f64,
    nu: f64,
    d: f64,
) -> Result<std::rc::Rc<ReactionTable>, ReactionError> {
    let first = (a_min.ln() / TABLE_STEP).floor();
    let steps = ((a_max.ln() / TABLE_STEP - first).ceil()).max(1.0);
    let key = (nu.to_bits(), d.to_bits(), first as i64, steps as i64);
    if let Some(t) =
        TABLES.with_borrow(|kept| kept.iter().find(|(k, _)| *k == key).map(|(_, t)| t.clone()))
    {
        return Ok(t);
    }
    let (lo, hi) = (first * TABLE_STEP, (first + steps) * TABLE_STEP);
    let table = std::rc::Rc::new(ReactionTable::new(
        lo.exp(),
        hi.exp(),
        nu,
        d,
        table_nodes(hi - lo),
    )?);
    TABLES.with_borrow_mut(|kept| {
        if kept.len() >= TABLES_KEPT {
            kept.clear();
        }
        kept.push((key, table.clone()));
    });
    Ok(table)
}

/// The plane-strain reactions of one soil (ν, D) over a range of `a0`, interpolated in `ln a0`
/// from their values at Chebyshev nodes (barycentric form, first-kind nodes; Berrut & Trefethen
/// 2004, *SIAM Review* 46(3):501–517): the parabolic profile's soil changes at every point of the
/// mesh, so evaluating the Hankel functions there costs most of its solve (BENCHMARKS.md).
struct ReactionTable {
    /// `ln a0` at the ends of the range.
    ends: (f64, f64),
    /// The nodes in `[−1, 1]`, their weights, the reactions there (`S_u`, `S_w`, `S_t`).
    nodes: Vec<(f64, f64, [Complex64; 3])>,
}

impl ReactionTable {
    fn new(
        a_min: f64,
        a_max: f64,
        nu: f64,
        d: f64,
        n: usize,
    ) -> Result<ReactionTable, ReactionError> {
        let ends = (a_min.ln(), a_max.ln());
        let mut nodes = Vec::with_capacity(n);
        for k in 0..n {
            let theta = std::f64::consts::PI * (k as f64 + 0.5) / n as f64;
            let x = theta.cos();
            let u = 0.5 * (ends.0 + ends.1) + 0.5 * (ends.1 - ends.0) * x;
            let r = plane_strain::reactions(u.exp(), nu, d)?;
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            nodes.push((x, sign * theta.sin(), [r.horizontal, r.vertical, r.torsion]));
        }
        Ok(ReactionTable { ends, nodes })
    }

    /// The reactions at `a0` (inside the range).
    fn at(&self, a0: f64) -> plane_strain::Reactions {
        let (lo, hi) = self.ends;
        let x = (2.0 * a0.ln() - lo - hi) / (hi - lo);
        let zero = Complex64::new(0.0, 0.0);
        let (mut num, mut den) = ([zero; 3], 0.0);
        for (xk, wk, fk) in &self.nodes {
            let dx = x - xk;
            if dx == 0.0 {
                return reactions_of(fk);
            }
            let c = wk / dx;
            den += c;
            for (n, f) in num.iter_mut().zip(fk) {
                *n += c * f;
            }
        }
        reactions_of(&num.map(|n| n / den))
    }
}

fn reactions_of(f: &[Complex64; 3]) -> plane_strain::Reactions {
    plane_strain::Reactions {
        horizontal: f[0],
        vertical: f[1],
        torsion: f[2],
    }
}

/// [`fe`], the parabolic profile's reactions from a [`ReactionTable`] when `tabulate`, else
/// evaluated at every point (the tests compare the two).
fn fe_with(
    pile: &PileSoil,
    a0: f64,
    max_element: f64,
    tabulate: bool,
) -> Result<HeadImpedances, ReactionError> {
    let len = pile.slenderness;
    let nodes = fe_nodes(pile, a0, max_element)?;
    let gauss = gauss4();
    // The range of the local a0 over the mesh: a0 at the tip, the most at the first point.
    let table = match &pile.profile {
        Profile::Parabolic if tabulate && nodes.len() > 1 => {
            let top = pile.profile.local(pile, gauss[0].0 * nodes[1], len);
            let a_max = a0 * top.frequency_factor;
            (a_max > a0 * (1.0 + 1e-9))
                .then(|| shared_table(a0, a_max, pile.soil_poisson_ratio, pile.soil_damping_ratio))
                .transpose()?
        }
        _ => None,
    };
    let zero = Complex64::new(0.0, 0.0);
    let (kap_w, kap_t) = pile.tip_springs(a0);
    // Condensed stiffness of the part below the current node, on (w, w') for all three
    // problems (the rods use Hermite elements too: their error is O(h⁴) instead of O(h²)).
    let mut below_beam: C2 = [[zero; 2]; 2];
    let tip_spring = |kappa: Complex64| -> C2 {
        match pile.axial_tip {
            AxialTip::Floating => [[kappa, zero], [zero, zero]],
            AxialTip::EndBearing => [[zero; 2]; 2],
        }
    };
    let rod_free_at_tip = match pile.axial_tip {
        AxialTip::Floating => [true, true],
        AxialTip::EndBearing => [false, true],
    };
    let mut below_w = tip_spring(kap_w);
    let mut below_t = tip_spring(kap_t);
    let mut last: Option<(super::profile::LocalSoil, [Complex64; 3])> = None;
    let mut first = true;
    for e in (0..nodes.len() - 1).rev() {
        let (s0, s1) = (nodes[e], nodes[e + 1]);
        let h = s1 - s0;
        // Winkler matrices ∫ k N_i N_j ds with Hermite shapes, for the three problems.
        let mut wb = [[zero; 4]; 4];
        let mut ww = [[zero; 4]; 4];
        let mut wt = [[zero; 4]; 4];
        for (xi, wgt) in gauss {
            let soil = pile.profile.local(pile, s0 + xi * h, len);
            // In a layer the soil is the same at every point: its Winkler terms once (the
            // plane-strain reactions are the costly part, docs/theory.md §2.2).
            let [ku, kw, kt] = match last {
                Some((at, k)) if at == soil => k,
                _ => {
                    let a = a0 * soil.frequency_factor;
                    let r = match &table {
                        Some(t) => t.at(a),
                        None => plane_strain::reactions(a, soil.poisson_ratio, soil.damping_ratio)?,
                    };
                    let k = pile.winkler(a0, soil.modulus, &r);
                    last = Some((soil, k));
                    k
                }
            };
            let n = hermite(xi, h);
            for i in 0..4 {
                for j in 0..4 {
                    let nn = wgt * h * n[i] * n[j];
                    wb[i][j] += ku * nn;
                    ww[i][j] += kw * nn;
                    wt[i][j] += kt * nn;
                }
            }
        }
        let kb = beam_element_stiffness(h);
        let kr = rod_element_stiffness(h);
        for i in 0..4 {
            for j in 0..4 {
                wb[i][j] += kb[i][j];
                ww[i][j] += kr[i][j];
                wt[i][j] += kr[i][j];
            }
        }
        let (free_b, free_r) = if first {
            let b = match pile.bending_tip {
                BendingTip::Hinged => [false, true],
                BendingTip::Fixed => [false, false],
                BendingTip::Free => [true, true],
            };
            (b, rod_free_at_tip)
        } else {
            ([true, true], [true, true])
        };
        below_beam = condense_beam(&wb, &below_beam, free_b)?;
        below_w = condense_beam(&ww, &below_w, free_r)?;
        below_t = condense_beam(&wt, &below_t, free_r)?;
        first = false;
    }
    // The rods carry no moment at the head: condense their head slope w' as well.
    let rod_head = |m: &C2| -> Result<Complex64, ReactionError> {
        if m[1][1].norm() == 0.0 {
            return Err(invalid("the pile's rod equation is singular".into()));
        }
        Ok(m[0][0] - m[0][1] * m[1][0] / m[1][1])
    };
    Ok(HeadImpedances {
        a0,
        f7: below_beam[1][1],
        f9: -0.5 * (below_beam[0][1] + below_beam[1][0]),
        f11: below_beam[0][0],
        f18: rod_head(&below_w)?,
        ft: rod_head(&below_t)?,
    })
}

/// Hermite cubic shape functions on an element of length `h` at `ξ ∈ [0, 1]`
/// (DOFs w0, w0', w1, w1').
fn hermite(xi: f64, h: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        h * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        h * (x3 - x2),
    ]
}

/// Euler–Bernoulli element stiffness with EI = 1 (any FE text, e.g. Przemieniecki 1968).
fn beam_element_stiffness(h: f64) -> [[Complex64; 4]; 4] {
    let c = 1.0 / (h * h * h);
    let k = [
        [12.0, 6.0 * h, -12.0, 6.0 * h],
        [6.0 * h, 4.0 * h * h, -6.0 * h, 2.0 * h * h],
        [-12.0, -6.0 * h, 12.0, -6.0 * h],
        [6.0 * h, 2.0 * h * h, -6.0 * h, 4.0 * h * h],
    ];
    k.map(|row| row.map(|v| Complex64::new(c * v, 0.0)))
}

/// Axial (or torsional) element stiffness `∫ N_i' N_j' ds` of the Hermite shapes with EA = 1
/// (the matrix known from beam buckling as the geometric stiffness, e.g. Przemieniecki 1968).
fn rod_element_stiffness(h: f64) -> [[Complex64; 4]; 4] {
    let c = 1.0 / (30.0 * h);
    let k = [
        [36.0, 3.0 * h, -36.0, 3.0 * h],
        [3.0 * h, 4.0 * h * h, -3.0 * h, -h * h],
        [-36.0, -3.0 * h, 36.0, -3.0 * h],
        [3.0 * h, -h * h, -3.0 * h, 4.0 * h * h],
    ];
    k.map(|row| row.map(|v| Complex64::new(c * v, 0.0)))
}

/// Condense the bottom node of a beam element (with `below` added to it) onto its top node;
/// `free` says which bottom DOFs (w, w') are free; constrained ones are zero.
fn condense_beam(
    ke: &[[Complex64; 4]; 4],
    below: &C2,
    free: [bool; 2],
) -> Result<C2, ReactionError> {
    let idx: Vec<usize> = (0..2).filter(|&i| free[i]).collect();
    let mut top: C2 = [[ke[0][0], ke[0][1]], [ke[1][0], ke[1][1]]];
    let singular = || invalid("the pile's bending equation is singular".into());
    match idx.len() {
        0 => {}
        1 => {
            let f = idx[0];
            let dd = ke[2 + f][2 + f] + below[f][f];
            if dd.norm() == 0.0 {
                return Err(singular());
            }
            for (i, row) in top.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v -= ke[i][2 + f] * ke[2 + f][j] / dd;
                }
            }
        }
        _ => {
            let d00 = ke[2][2] + below[0][0];
            let d01 = ke[2][3] + below[0][1];
            let d10 = ke[3][2] + below[1][0];
            let d11 = ke[3][3] + below[1][1];
            let det = d00 * d11 - d01 * d10;
            if det.norm() == 0.0 {
                return Err(singular());
            }
            let inv = [[d11 / det, -d01 / det], [-d10 / det, d00 / det]];
            for (i, row) in top.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    let mut s = Complex64::new(0.0, 0.0);
                    for p in 0..2 {
                        for q in 0..2 {
                            s += ke[i][2 + p] * inv[p][q] * ke[2 + q][j];
                        }
                    }
                    *v -= s;
                }
            }
        }
    }
    Ok(top)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parabolic(modulus_ratio: f64, slenderness: f64, damping: f64) -> PileSoil {
        PileSoil {
            modulus_ratio,
            shear_modulus_ratio: modulus_ratio / 2.5,
            slenderness,
            density_ratio: 1.0 / 0.7,
            soil_poisson_ratio: 0.35,
            soil_damping_ratio: damping,
            profile: Profile::Parabolic,
            bending_tip: BendingTip::Hinged,
            axial_tip: AxialTip::Floating,
            pile_inertia: true,
        }
    }

    #[test]
    fn a_reaction_table_with_its_nodes_is_the_reactions_over_its_range() {
        // 200 points across each range against the direct evaluation (Hankel functions): 1e-10
        // relative, for slow and fast loading, elastic and damped soil, two Poisson's ratios.
        // The ranges: 40 in a0 (`TABLE_NODES` nodes), and the kept tables' whole octaves, up to
        // the range a mesh needs (29 a0 at L/r0 = 1000) rounded up and an octave more: 2 to 256
        // (`table_nodes(width)` nodes, which is `TABLE_NODES` for 40).
        assert_eq!(table_nodes(40f64.ln()), TABLE_NODES);
        let widths = [40f64.ln()]
            .into_iter()
            .chain([1, 3, 6, 8].map(|k| k as f64 * TABLE_STEP));
        for width in widths {
            for a0 in [0.001, 0.01, 0.3, 8.0] {
                for (nu, d) in [(0.35, 0.0), (0.45, 0.05)] {
                    let t = ReactionTable::new(a0, a0 * width.exp(), nu, d, table_nodes(width))
                        .unwrap();
                    for k in 0..200 {
                        let a = a0 * (width * k as f64 / 199.0).exp();
                        let r = plane_strain::reactions(a, nu, d).unwrap();
                        let q = t.at(a);
                        for (x, y) in [
                            (q.horizontal, r.horizontal),
                            (q.vertical, r.vertical),
                            (q.torsion, r.torsion),
                        ] {
                            let e = (x - y).norm() / y.norm();
                            assert!(e < 1e-10, "range e^{width}, a0 {a0}, ν {nu}, D {d}: {e:e}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_tabulated_reactions_give_the_parabolic_pile_of_the_evaluated_ones() {
        // The same mesh with the reactions from the table and evaluated at every point. The
        // table's error (1e-10 or less, above) is not what limits the agreement: the head
        // constants of a stiff pile in soft soil amplify any change in the last digits of the
        // reactions (the 1/h³ beam terms of the 0.02 r0 elements at the head, docs/theory.md
        // §2.3), measured at up to 3.4e-6 of f11 (E_p/G 10 000, L/r0 100) however many nodes the
        // table has (28, 36, 48 and 64 gave the same). 1e-5: below the finite elements' own
        // accuracy (10⁻⁶ in the stiffer terms, "4 digits" against the independent tables).
        for (ep_g, len) in [(1000.0, 30.0), (10_000.0, 100.0), (300.0, 10.0)] {
            for damping in [0.0, 0.05] {
                for a0 in [0.01, 0.3, 1.5, 8.0] {
                    let p = parabolic(ep_g, len, damping);
                    let table = fe_with(&p, a0, FE_MAX_ELEMENT_R0, true).unwrap();
                    let direct = fe_with(&p, a0, FE_MAX_ELEMENT_R0, false).unwrap();
                    for (name, a, b) in [
                        ("f7", table.f7, direct.f7),
                        ("f9", table.f9, direct.f9),
                        ("f11", table.f11, direct.f11),
                        ("f18", table.f18, direct.f18),
                        ("fT", table.ft, direct.ft),
                    ] {
                        let e = (a - b).norm() / b.norm();
                        assert!(
                            e < 1e-5,
                            "{name} at E/G {ep_g}, L/r0 {len}, D {damping}, a0 {a0}: {e:e}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn a_kept_table_gives_the_numbers_a_new_one_would() {
        // A pile solved at the harmonics of one load, then again with nothing kept: the same
        // numbers bit for bit (a table is a function of its key), and the range of each a0
        // inside its table.
        let p = parabolic(1000.0, 30.0, 0.05);
        let solve = || -> Vec<Complex64> {
            (1..=12)
                .flat_map(|m| {
                    let f = fe(&p, 0.05 * m as f64, FE_MAX_ELEMENT_R0).unwrap();
                    [f.f7, f.f9, f.f11, f.f18, f.ft]
                })
                .collect()
        };
        TABLES.with_borrow_mut(Vec::clear);
        let first = solve();
        let kept = TABLES.with_borrow(Vec::len);
        assert!((1..12).contains(&kept), "{kept} tables for 12 harmonics");
        let again = solve();
        TABLES.with_borrow_mut(Vec::clear);
        let fresh = solve();
        assert_eq!(first, again);
        assert_eq!(first, fresh);
        for a in [0.05, 0.6, 7.3] {
            let t = shared_table(a, 20.0 * a, 0.35, 0.05).unwrap();
            assert!(
                t.ends.0 <= a.ln() && (20.0 * a).ln() <= t.ends.1,
                "{a}: {:?}",
                t.ends
            );
        }
    }
}
