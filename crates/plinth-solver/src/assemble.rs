//! Assembly: a validated case becomes M, C, K at the combined C.G., its loads there and its output points.
//!
//! Each support's impedance at its own point is moved to the C.G. by `Tᵀ K T` (seed Eq. 1):
//! the soil under the base ([`crate::block`]) and every pile head ([`crate::piles`]). What the
//! report shows of the supports (mass properties, soil constants, the pile group) is kept beside
//! the matrices in [`Foundation`], so nothing is validated or assembled twice.

use crate::block::{BlockAssembly, SoilModel};
use crate::case::block::{BlockCase, ValidBlock};
use crate::case::piles::{PileCase, ValidPiles};
use crate::case::{validate, Case, ValidCase};
use crate::error::{InputProblem, SolveError};
use crate::fourier::law_spectrum;
use crate::interaction::Interaction;
use crate::load::LoadComponent;
use crate::piles::{ImpedanceMode, PileFoundation, PileGroup};
use crate::range::{scale_in_range, OutOfRange, Quantity};
use crate::steady_state::SteadyState;
use crate::system::{Assembled, LinearSystem, ResponsePoint};
use crate::warning::Warning;
use nalgebra::{DMatrix, Matrix6};
use std::f64::consts::TAU;

/// A case assembled: the problem the solver works on and the supports it was built from.
pub struct AssembledCase {
    /// M, C, K, loads and output points at the reference point.
    pub assembled: Assembled,
    /// The supports' own results (for reports and sweeps).
    pub foundation: Foundation,
}

/// What a case's supports are, as assembled.
#[derive(Clone, Debug, PartialEq)]
pub enum Foundation {
    /// A general system: its matrices are all there is.
    General,
    /// A block on soil: mass properties and the soil's constants.
    Block(Box<BlockAssembly>),
    /// A block on piles.
    Piles(Box<PiledBlock>),
}

/// A block on piles, as assembled.
#[derive(Clone, Debug, PartialEq)]
pub struct PiledBlock {
    /// The block's mass properties, and the soil under its base (used when `base_soil`).
    pub block: BlockAssembly,
    /// The piles: Novak's constants, head matrices, transforms to the C.G.
    pub group: PileGroup,
    /// Dotted path of the JSON entry each pile comes from.
    pub origins: Vec<String>,
    /// Whether the soil under the base is a support too.
    pub base_soil: bool,
    /// The soil under the base at the C.G. (zero when not a support).
    pub base_stiffness: Matrix6<f64>,
    /// Its dashpots at the C.G. (zero when not a support).
    pub base_damping: Matrix6<f64>,
}

/// Assemble a validated case. Fails (naming the field) only where a support's constants cannot
/// be computed from values that are valid one by one (Novak's constants of a pile).
pub fn assemble(valid: &ValidCase) -> Result<AssembledCase, Vec<InputProblem>> {
    let assembled = assemble_unchecked(valid)?;
    check_range(&assembled.assembled).map_err(|e| vec![e.into()])?;
    if let Foundation::Block(block) = &assembled.foundation {
        // The report shows them: a mass ratio m/(ρ r0³) of a soil density of 1e-320 is infinite
        // while K and C stay in range.
        let constants = block.soil_constants.iter().flat_map(|c| {
            [
                c.equivalent_radius_m,
                c.inertia,
                c.stiffness,
                c.mass_ratio,
                c.damping_ratio,
                c.dashpot,
            ]
        });
        if !constants
            .into_iter()
            .all(|x| x.is_finite() && (x == 0.0 || crate::range::in_range(x)))
        {
            return Err(vec![OutOfRange::new(Quantity::SoilConstants)
                .named(&assembled.assembled.inputs)
                .into()]);
        }
    }
    Ok(assembled)
}

/// Whether what the solves work on is in the representable range ([`crate::range`]): M, C, K
/// (for frequency-dependent piles at the reference frequency; every harmonic's `Z(ω)` is checked
/// by its solve), every load moved to the C.G., every output point's map. Inputs valid one by
/// one can overflow these (a shear modulus of 1e308 Pa times the base area), and a non-finite
/// matrix would reach the eigen-solvers and the SVD of a singular K, which do not terminate on it.
pub fn check_range(a: &Assembled) -> Result<(), OutOfRange> {
    check_system(&a.system).map_err(|e| e.named(&a.inputs))?;
    if a.loads.iter().any(|l| !scale_in_range(l.pattern.iter())) {
        return Err(OutOfRange::new(Quantity::LoadPattern).named(&a.inputs));
    }
    if a.points.iter().any(|p| !scale_in_range(p.map.iter())) {
        return Err(OutOfRange::new(Quantity::PointResponse).named(&a.inputs));
    }
    Ok(())
}

/// Whether M, C and K are finite with scales in range (the inputs responsible not yet named).
pub fn check_system(s: &LinearSystem) -> Result<(), OutOfRange> {
    for (q, m) in [
        (Quantity::Stiffness, &s.stiffness),
        (Quantity::Mass, &s.mass),
        (Quantity::Damping, &s.damping),
    ] {
        if !scale_in_range(m.iter()) {
            return Err(OutOfRange::new(q));
        }
    }
    Ok(())
}

fn assemble_unchecked(valid: &ValidCase) -> Result<AssembledCase, Vec<InputProblem>> {
    match valid {
        ValidCase::General(g) => Ok(AssembledCase {
            assembled: Assembled {
                system: g.system.clone(),
                frequency_dependent: None,
                loads: g.loads.clone(),
                points: Vec::new(),
                inputs: g.inputs.clone(),
                case_warnings: Vec::new(),
            },
            foundation: Foundation::General,
        }),
        ValidCase::Block(b) => {
            let (assembled, block) = assemble_block(b);
            Ok(AssembledCase {
                assembled,
                foundation: Foundation::Block(Box::new(block)),
            })
        }
        ValidCase::Piles(p) => {
            let (assembled, piled) = assemble_piles(p)?;
            Ok(AssembledCase {
                assembled,
                foundation: Foundation::Piles(Box::new(piled)),
            })
        }
    }
}

/// The block part: M, C, K of the block on the soil under its base, loads and points.
///
/// Output points: `combined C.G.`, each unit by name, `block C.G.`, `base centre A`, the
/// block's top and base corners, then the case's `points`.
fn assemble_block(v: &ValidBlock) -> (Assembled, BlockAssembly) {
    // The mass properties of the validation (which checked that the total mass is positive).
    let assembly = v
        .model
        .assemble_with(v.model.parts(), v.mass_properties.clone());
    let cg = assembly.cg_m();
    let mut points: Vec<ResponsePoint> = vec![assembly.response_point("combined C.G.", cg)];
    for (name, p) in v.model.named_points_m().into_iter().chain(v.points.clone()) {
        points.push(assembly.response_point(name, p));
    }
    let loads = v
        .loads
        .iter()
        .map(|l| LoadComponent {
            name: l.name.clone(),
            pattern: assembly.load_pattern(l.point_m, l.direction),
            law: l.law.clone(),
            machine: l.machine,
        })
        .collect();
    let frequency_dependent = v.model.frequency_dependent(&assembly);
    let mut case_warnings = v.warnings.clone();
    if let Some((freq_hz, model, z)) = &assembly.impedance {
        case_warnings.extend(soil_model_warnings(
            v,
            *model,
            *freq_hz,
            z.a0.iter().copied().fold(0.0, f64::max),
            frequency_dependent.is_some(),
        ));
    }
    let assembled = Assembled {
        system: assembly.system.clone(),
        frequency_dependent: frequency_dependent
            .map(|z| Box::new(z) as Box<dyn crate::system::DynamicStiffness>),
        loads,
        points,
        inputs: v.inputs.clone(),
        case_warnings,
    };
    (assembled, assembly)
}

/// What a case on a frequency-dependent soil model is told: the reference frequency its modes
/// use, and the load harmonics (or the reference frequency) beyond the `a0` its source covers
/// (docs/theory.md §1.6; `a0` the largest of the modes').
fn soil_model_warnings(
    v: &ValidBlock,
    model: SoilModel,
    freq_hz: f64,
    a0: f64,
    every_harmonic: bool,
) -> Vec<Warning> {
    let model_title = model.title();
    let mut out = vec![Warning::SoilAtReferenceFrequency {
        model: model_title,
        freq_hz,
        a0,
        frequency_dependent: every_harmonic,
    }];
    let Some(a0_max) = model.a0_max() else {
        return out;
    };
    // a0 is proportional to ω.
    let a0_of = |w: f64| {
        if freq_hz > 0.0 {
            a0 * w / (freq_hz * TAU)
        } else {
            0.0
        }
    };
    let beyond: Vec<f64> = if every_harmonic {
        let w: Vec<f64> = v
            .loads
            .iter()
            .flat_map(|l| law_spectrum(&l.law, None).terms.into_iter().map(|(w, _)| w))
            .filter(|&w| a0_of(w) > a0_max)
            .collect();
        let mut sorted: Vec<f64> = crate::order::argsort(&w)
            .into_iter()
            .map(|i| w[i])
            .collect();
        sorted.dedup();
        sorted
    } else {
        Vec::new()
    };
    if let (Some(lo), Some(hi)) = (beyond.first(), beyond.last()) {
        out.push(Warning::SoilBeyondRange {
            model: model_title,
            a0_max,
            harmonics: beyond.len(),
            freq_hz: [lo / TAU, hi / TAU],
            a0_reached: a0_of(*hi),
        });
    } else if a0 > a0_max {
        out.push(Warning::SoilBeyondRange {
            model: model_title,
            a0_max,
            harmonics: 0,
            freq_hz: [freq_hz; 2],
            a0_reached: a0,
        });
    }
    out
}

/// The block on its piles (and on the soil under its base when `base_soil`); output points
/// those of the block, then every pile head (`<name> head`).
fn assemble_piles(v: &ValidPiles) -> Result<(Assembled, PiledBlock), Vec<InputProblem>> {
    let (mut assembled, block) = assemble_block(&v.block);
    let cg = block.cg_m();
    let group = PileGroup::new(
        v.piles.clone(),
        v.soil.clone(),
        cg,
        v.impedance,
        v.reference_a0,
    )
    .and_then(|g| g.with_interaction(v.interaction))
    .map_err(|e| {
        vec![InputProblem::new(
            v.origins
                .get(e.pile)
                .cloned()
                .unwrap_or_else(|| "piles".into()),
            format!("Novak's constants could not be computed: {}", e.error),
        )]
    })?;
    let (base_stiffness, base_damping) = if v.base_soil {
        (
            to_matrix6(&block.system.stiffness),
            to_matrix6(&block.system.damping),
        )
    } else {
        (Matrix6::zeros(), Matrix6::zeros())
    };
    let model = PileModel::new(
        &group,
        &block.system.dof_names,
        &block.system.mass,
        base_stiffness,
        base_damping,
    );
    assembled.system = model.system;
    if let Some(foundation) = model.frequency_dependent {
        assembled.frequency_dependent = Some(Box::new(foundation));
    }
    assembled
        .points
        .extend(group.piles().iter().zip(group.heads()).map(|(p, h)| {
            let r = p.head_m - cg;
            ResponsePoint {
                name: format!("{} head", p.name),
                position_m: [r.x, r.y, r.z],
                map: to_dmatrix(&h.transform),
            }
        }));
    let piled = PiledBlock {
        block,
        group,
        origins: v.origins.clone(),
        base_soil: v.base_soil,
        base_stiffness,
        base_damping,
    };
    Ok((assembled, piled))
}

/// A pile case's dynamic model at one soil G: what [`assemble`] puts in its [`Assembled`], and
/// what a sweep over G solves at each G ([`crate::sweep`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PileModel {
    /// M, C, K at the combined C.G. (at the reference `a0` for frequency-dependent piles).
    pub system: LinearSystem,
    /// `Z(ω)` at each harmonic when the piles' impedances are frequency dependent.
    pub frequency_dependent: Option<PileFoundation>,
}

impl PileModel {
    /// The block of mass matrix `mass` (DOFs `dof_names`) on the piles of `group`, plus the soil
    /// under the base `base_k`, `base_c` at the C.G. (zero when not included).
    pub fn new(
        group: &PileGroup,
        dof_names: &[String],
        mass: &DMatrix<f64>,
        base_k: Matrix6<f64>,
        base_c: Matrix6<f64>,
    ) -> Self {
        let frequency_dependent = (group.mode() == ImpedanceMode::FrequencyDependent
            || group.interaction() == Interaction::Dynamic)
            .then(|| PileFoundation {
                group: group.clone(),
                mass: to_matrix6(mass),
                base_stiffness: base_k,
                base_damping: base_c,
            });
        PileModel {
            system: LinearSystem {
                dof_names: dof_names.to_vec(),
                mass: mass.clone(),
                damping: to_dmatrix(&(base_c + group.damping_at_cg())),
                stiffness: to_dmatrix(&(base_k + group.stiffness_at_cg())),
            },
            frequency_dependent,
        }
    }
}

fn to_dmatrix(m: &Matrix6<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(6, 6, |i, j| m[(i, j)])
}

fn to_matrix6(m: &DMatrix<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|i, j| m[(i, j)])
}

// Shorthands for callers that start from a case (the CLI's and the tests'): validate, then
// assemble. Written here, beside the assembly, so that `case/` stays the format and its checks.

/// Validate and assemble `case`.
pub fn assemble_case(case: &Case) -> Result<AssembledCase, Vec<InputProblem>> {
    assemble(&validate(case)?)
}

/// The case the JSON document `doc` holds, read ([`crate::case::case_from_value`]), validated
/// and assembled: the one chain every caller that starts from a document uses (the sweeps'
/// plain points, the explorer, the seed's figures, the page's worker), each mapping the problems
/// its own way.
pub fn assembled_from_value(doc: &serde_json::Value) -> Result<AssembledCase, Vec<InputProblem>> {
    assemble(&crate::case::valid_from_value(doc)?)
}

impl Case {
    /// Validate and assemble: the problem the solver works on, or every problem with the input.
    pub fn assemble(&self) -> Result<Assembled, Vec<InputProblem>> {
        assemble_case(self).map(|a| a.assembled)
    }
}

impl BlockCase {
    /// Validate and assemble: M, C, K at the C.G. and the block's own results.
    pub fn assemble(&self) -> Result<Assembled, Vec<InputProblem>> {
        let assembled = assemble_block(&self.validate()?).0;
        check_range(&assembled).map_err(|e| vec![e.into()])?;
        Ok(assembled)
    }

    /// The model in solver form (validated): mass properties and soil constants as numbers.
    pub fn block_assembly(&self) -> Result<BlockAssembly, Vec<InputProblem>> {
        Ok(assemble_block(&self.validate()?).1)
    }
}

impl PileCase {
    /// Validate and assemble.
    pub fn assemble(&self) -> Result<Assembled, Vec<InputProblem>> {
        let assembled = assemble_piles(&self.validate()?)?.0;
        check_range(&assembled).map_err(|e| vec![e.into()])?;
        Ok(assembled)
    }

    /// The validated pile group (Novak's constants, head matrices, transforms to the C.G.).
    pub fn pile_group(&self) -> Result<PileGroup, Vec<InputProblem>> {
        assemble_piles(&self.validate()?).map(|(_, p)| p.group)
    }

    /// Force and moment the cap applies to each pile head, `(pile name, steady state with rows
    /// Fx Fy Fz Mx My Mz in N and N·m)`, from the steady state `cg` of this case's C.G.
    /// ([`PileGroup::head_forces`]).
    pub fn pile_head_forces(
        &self,
        cg: &SteadyState,
    ) -> Result<Vec<(String, SteadyState)>, SolveError> {
        let group = self.pile_group().map_err(SolveError::Invalid)?;
        let forces = group.head_forces(cg)?;
        Ok(group
            .piles()
            .iter()
            .map(|p| p.name.clone())
            .zip(forces)
            .collect())
    }
}
