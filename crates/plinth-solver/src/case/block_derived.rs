//! What a block's dimensions imply: its centre from the centre of its top face, its mass from a
//! density; a mass given directly checked against them; and the switch between the two ways of
//! giving each, keeping the block as it is.
//!
//! A student who changes the depth of a block whose mass and centre were typed as numbers would
//! get results for a block that cannot exist (the old mass at the old centre). So the presets
//! give the block by its top face and its density, and both follow the dimensions; a mass or a
//! centre given directly is an override, and a mass that disagrees with the dimensions is said.

use super::block::BlockSpec;
use crate::mass::DEFAULT_CONCRETE_DENSITY_KG_M3;
use crate::warning::Warning;

/// How far a mass given directly may differ from the block's volume at 2400 kg/m³ before it is
/// flagged (relative). Normal-weight concrete is 24 kN/m³ plain and 25 kN/m³ reinforced
/// (EN 1991-1-1 Table A.1, docs/theory.md §6), i.e. 0 to +6 % from 2400 kg/m³; 10 % leaves room
/// for a rounded mass and for pockets and bolt holes, and still catches a mass left over from
/// another depth (1.5 → 0.8 m is −47 %).
pub const GIVEN_MASS_REL_TOL: f64 = 0.10;

/// What a valid block's inputs give, shown beside them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockDerived {
    /// `size_x · size_y · depth` (m³).
    pub volume_m3: f64,
    /// The block's mass (kg): given, or volume × density.
    pub mass_kg: f64,
    /// The density (kg/m³): given (or 2400 by default), or implied by a given mass.
    pub density_kg_m3: f64,
    /// The mass is given directly (not from a density).
    pub mass_given: bool,
    /// Its centre (m).
    pub centre_m: [f64; 3],
    /// The centre of its top face (m).
    pub top_centre_m: [f64; 3],
    /// The centre is given directly (not from the top face).
    pub centre_given: bool,
}

impl BlockSpec {
    /// `size_x · size_y · depth` (m³).
    pub fn volume_m3(&self) -> f64 {
        self.size_x * self.size_y * self.depth
    }

    /// The block's centre (m): `centre` when given, else `depth / 2` below `top_centre` (the
    /// origin when neither is given, which validation refuses).
    pub fn centre_m(&self) -> [f64; 3] {
        match (self.centre, self.top_centre) {
            (Some(c), _) => c,
            (None, Some([x, y, z])) => [x, y, z - self.depth / 2.0],
            (None, None) => [0.0; 3],
        }
    }

    /// The block's mass (kg): `mass` when given, else volume × density (2400 kg/m³ by default).
    pub fn mass_kg(&self) -> f64 {
        self.mass.unwrap_or_else(|| {
            self.volume_m3() * self.density.unwrap_or(DEFAULT_CONCRETE_DENSITY_KG_M3)
        })
    }

    /// What the inputs give (mass, density, centre, top face), for the page to show beside them.
    pub fn derived(&self) -> BlockDerived {
        let centre_m = self.centre_m();
        let volume_m3 = self.volume_m3();
        let mass_kg = self.mass_kg();
        BlockDerived {
            volume_m3,
            mass_kg,
            density_kg_m3: match self.mass {
                Some(m) => m / volume_m3,
                None => self.density.unwrap_or(DEFAULT_CONCRETE_DENSITY_KG_M3),
            },
            mass_given: self.mass.is_some(),
            centre_m,
            top_centre_m: [centre_m[0], centre_m[1], centre_m[2] + self.depth / 2.0],
            centre_given: self.centre.is_some(),
        }
    }

    /// A mass given directly that differs from the volume at 2400 kg/m³ by more than
    /// [`GIVEN_MASS_REL_TOL`] (`None` for a mass from a density, or one that agrees).
    pub fn given_mass_check(&self) -> Option<Warning> {
        let given_kg = self.mass?;
        let from_dimensions_kg = self.volume_m3() * DEFAULT_CONCRETE_DENSITY_KG_M3;
        let differs = (given_kg / from_dimensions_kg - 1.0).abs() > GIVEN_MASS_REL_TOL;
        (differs && from_dimensions_kg.is_finite() && from_dimensions_kg > 0.0).then_some(
            Warning::BlockMassDiffersFromDimensions {
                given_kg,
                from_dimensions_kg,
            },
        )
    }

    /// The same block with its mass given directly (the mass it has now).
    pub fn with_mass_given(&self) -> BlockSpec {
        BlockSpec {
            mass: Some(self.mass_kg()),
            density: None,
            ..self.clone()
        }
    }

    /// The same block with its mass from a density (the density its mass implies now).
    pub fn with_mass_from_density(&self) -> BlockSpec {
        BlockSpec {
            density: Some(self.derived().density_kg_m3),
            mass: None,
            ..self.clone()
        }
    }

    /// The same block with its centre given directly (where it is now).
    pub fn with_centre_given(&self) -> BlockSpec {
        BlockSpec {
            centre: Some(self.centre_m()),
            top_centre: None,
            ..self.clone()
        }
    }

    /// The same block placed by the centre of its top face (where that is now).
    pub fn with_centre_from_top(&self) -> BlockSpec {
        BlockSpec {
            top_centre: Some(self.derived().top_centre_m),
            centre: None,
            ..self.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tolerance::{assert_close, Tol};

    // Tolerances: 1e-14 (relative, or absolute in m) is a few ulps, the round-off of the two or
    // three products and sums each value takes.

    /// The seed's 1.5 m block (Appendix 3) as the presets give it.
    fn seed_block() -> BlockSpec {
        BlockSpec {
            size_x: 2.0,
            size_y: 5.985,
            depth: 1.5,
            top_centre: Some([0.0, 0.425, -1.096]),
            centre: None,
            mass: None,
            density: Some(2400.0),
            embedment: None,
        }
    }

    #[test]
    fn the_seed_block_from_its_top_and_density_is_the_seeds_mass_and_centre() {
        let d = seed_block().derived();
        // Seed Appendix 3: 43 092 kg, centre at z = −1.846 m (exact decimal arithmetic).
        assert_close("mass", d.mass_kg, 43_092.0, Tol::rel(1e-14));
        assert_close("centre z", d.centre_m[2], -1.846, Tol::abs(1e-14));
        assert_close("top z", d.top_centre_m[2], -1.096, Tol::abs(1e-14));
    }

    #[test]
    fn a_change_of_depth_moves_the_centre_and_the_mass_and_keeps_the_top() {
        let b = BlockSpec {
            depth: 0.8,
            ..seed_block()
        };
        let d = b.derived();
        assert_close(
            "mass",
            d.mass_kg,
            2.0 * 5.985 * 0.8 * 2400.0,
            Tol::rel(1e-14),
        );
        assert_close("centre z", d.centre_m[2], -1.096 - 0.4, Tol::abs(1e-14));
        assert_close("top z", d.top_centre_m[2], -1.096, Tol::abs(1e-14));
    }

    #[test]
    fn switching_how_mass_and_centre_are_given_keeps_the_block() {
        let b = BlockSpec {
            depth: 0.8,
            ..seed_block()
        };
        let d = b.derived();
        for (what, other) in [
            ("mass given", b.with_mass_given()),
            ("centre given", b.with_centre_given()),
            ("both given", b.with_mass_given().with_centre_given()),
            (
                "and back",
                b.with_mass_given()
                    .with_centre_given()
                    .with_mass_from_density()
                    .with_centre_from_top(),
            ),
        ] {
            let o = other.derived();
            assert_close(what, o.mass_kg, d.mass_kg, Tol::rel(1e-14));
            for i in 0..3 {
                assert_close(what, o.centre_m[i], d.centre_m[i], Tol::abs(1e-14));
            }
        }
        assert!(b.with_mass_given().derived().mass_given);
        assert!(b.with_centre_given().derived().centre_given);
    }

    #[test]
    fn a_given_mass_is_flagged_only_outside_ten_per_cent_of_the_dimensions() {
        let at = |depth: f64, mass: f64| {
            BlockSpec {
                depth,
                mass: Some(mass),
                density: None,
                ..seed_block()
            }
            .given_mass_check()
        };
        // The seed's mass on its own block: no word; at 25 kN/m³ (reinforced, +6 %): none.
        assert_eq!(at(1.5, 43_092.0), None);
        assert_eq!(at(1.5, 43_092.0 * 2549.3 / 2400.0), None);
        // The case: the 1.5 m block's mass left on a 0.8 m block.
        match at(0.8, 43_092.0) {
            Some(Warning::BlockMassDiffersFromDimensions {
                given_kg,
                from_dimensions_kg,
            }) => {
                assert_eq!(given_kg, 43_092.0);
                assert_close("from dims", from_dimensions_kg, 22_982.4, Tol::rel(1e-12));
            }
            other => panic!("expected the mass to be flagged, got {other:?}"),
        }
        // A density never is.
        assert_eq!(seed_block().given_mass_check(), None);
    }

    #[test]
    fn a_block_is_placed_by_its_top_face_or_its_centre_exactly_once() {
        let refused_at = |edit: &dyn Fn(&mut serde_json::Value)| -> Vec<String> {
            let mut doc: serde_json::Value =
                serde_json::from_str(crate::presets::get("paper-block-1.5m").unwrap()).unwrap();
            edit(&mut doc["block"]);
            let case = crate::case::case_from_value(&doc).expect("the format");
            crate::case::validate(&case)
                .err()
                .unwrap_or_default()
                .into_iter()
                .map(|p| p.field)
                .collect()
        };
        assert_eq!(refused_at(&|_| {}), Vec::<String>::new());
        let neither = refused_at(&|b| {
            b.as_object_mut().unwrap().remove("top_centre");
        });
        assert_eq!(neither, ["block.top_centre"]);
        let both = refused_at(&|b| b["centre"] = serde_json::json!([0, 0.425, -1.846]));
        assert_eq!(both, ["block.centre"]);
    }
}
