//! Limits on the inputs of a scenario: the physical range of each quantity, with the reason for
//! its bounds, and caps that keep a run bounded in time and memory.

/// Most modes per direction a plate may ask for (M ≤ 200, i.e. 40 000 modes): a memory and
/// time bound — each mode holds a few dozen f64 of coefficients and state.
pub const MAX_MODES_PER_DIRECTION: i64 = 200;
/// Smallest short-side/long-side ratio accepted for a plate: the range over which Greenspon's
/// aspect fit f(r) of Eq. (26) is used. With b the long side, b·f(a/b) tends to the finite
/// added mass of a strip of width a, and its ratio to the exact potential-flow added mass of
/// mode (1,1) stays within the spread it already has for the square plate (measured by a
/// cell-integrated Rayleigh integral, 128 cells across, Richardson-extrapolated: 0.80 at 1:1,
/// 0.89 at 1:4, 0.77 at 1:20), then drifts (0.73 at 1:50): the fit is not extrapolated past 1:20.
pub const MIN_ASPECT_RATIO: f64 = 0.05;
/// The physical range accepted for a quantity, with the reason for its bounds. Values outside
/// are refused with the field named: within them, every derived quantity of the model is
/// representable in double precision (and [`crate::model::daa1::ModalSystem::check_finite`] is the
/// backstop for combinations of extremes).
#[derive(Debug, Clone, Copy)]
pub struct Range {
    pub lo: f64,
    pub hi: f64,
    pub unit: &'static str,
    pub reason: &'static str,
}

impl Range {
    /// The range [lo, hi] in `unit`, for `reason`.
    pub const fn new(lo: f64, hi: f64, unit: &'static str, reason: &'static str) -> Range {
        Range {
            lo,
            hi,
            unit,
            reason,
        }
    }
}

pub const LENGTH_M: Range = Range::new(1e-4, 1e3, "m", "from a 0.1 mm coupon to a 1 km structure");
pub const THICKNESS_M: Range = Range::new(1e-7, 10.0, "m", "from a 0.1 µm film to a 10 m slab");
pub const SOLID_DENSITY_KG_PER_M3: Range = Range::new(
    1.0,
    1e5,
    "kg/m³",
    "from aerogel to beyond the densest metals",
);
pub const MODULUS_PA: Range = Range::new(1e3, 1e13, "Pa", "from soft foam to beyond diamond");
pub const FLUID_DENSITY_KG_PER_M3: Range = Range::new(1.0, 1e5, "kg/m³", "any liquid");
pub const SOUND_SPEED_M_PER_S: Range = Range::new(1.0, 1e5, "m/s", "any liquid");
pub const PRESSURE_PA: Range = Range::new(
    1e-6,
    1e12,
    "Pa",
    "up to fifty times an explosive's detonation pressure",
);
pub const YIELD_STRESS_PA: Range = Range::new(
    1e5,
    1e11,
    "Pa",
    "from soft polymers to the strongest fibres",
);
pub const DECAY_TIME_S: Range =
    Range::new(1e-12, 1e3, "s", "from a picosecond to a quarter of an hour");
pub const CHARGE_MASS_KG: Range =
    Range::new(1e-6, 1e9, "kg", "from a milligram to a megaton of TNT");
pub const STANDOFF_M: Range = Range::new(1e-3, 1e6, "m", "from contact to 1000 km");
pub const AREAL_MASS_KG_PER_M2: Range =
    Range::new(1e-6, 1e7, "kg/m²", "from a foil to a 1 km steel slab");
pub const AREAL_STIFFNESS_N_PER_M3: Range =
    Range::new(0.0, 1e20, "N/m³", "from no spring to a rigid support");
pub const ADDED_MASS_KG_PER_M2: Range = Range::new(
    1e-9,
    1e9,
    "kg/m²",
    "a water column of nanometres to a million kilometres",
);
/// `structure.damping_ratio`: a modal viscous damping ratio, below critical (1).
pub const DAMPING_RATIO: Range = Range::new(
    0.0,
    0.99,
    "(a fraction of critical damping)",
    "0 is the paper's undamped plate; welded steel and composite panels lie near 0.005-0.05, and 1 is critical",
);
pub const TIME_STEP_S: Range = Range::new(
    1e-15,
    1e3,
    "s",
    "from a femtosecond to a quarter of an hour",
);
/// `solver.tolerance`: the relative error in the peak deflection an NSFD or RK4 run may carry
/// ([`crate::simulate::accuracy`]).
pub const TOLERANCE: Range = Range::new(
    1e-9,
    0.5,
    "(a fraction of the peak)",
    "below 1e-9 the estimate meets the rounding of the runs it compares; above 0.5 the peak would not be an answer",
);
pub const DURATION_S: Range = Range::new(1e-15, 1e6, "s", "up to eleven days");
/// A plate side \[m\] above which a scenario warns: inside [`LENGTH_M`], but longer than any
/// panel between stiffeners this plate model describes (a hull's longest plates are a few
/// metres), and the size a length typed in millimetres takes.
pub const PLAUSIBLE_SIDE_M: f64 = 20.0;
/// A plate thickness \[m\] above which a scenario warns: 0.2 m of steel or laminate is a slab,
/// not a panel.
pub const PLAUSIBLE_THICKNESS_M: f64 = 0.2;
/// The longer side over the thickness above which a scenario warns: beyond 1000 a panel of
/// these materials is a membrane under any load the model carries, and such a ratio most often
/// means a side or a thickness in the wrong unit.
pub const PLAUSIBLE_SLENDERNESS: f64 = 1000.0;
/// |D16|/D11 or |D26|/D22 above which a scenario warns that the Navier solution drops a
/// coupling that is no longer small: 5 %, about the size of the paper's own CFRP plate (5.7 %).
pub const BENDING_TWISTING_WARNING: f64 = 0.05;
/// Most plies in a laminate: real laminates have tens to hundreds.
pub const MAX_PLIES: usize = 10_000;

/// Most output rows `simulate` will produce (duration/time_step/output_every), a memory bound.
pub const MAX_OUTPUT_ROWS: f64 = 2.0e7;
/// Most grid points per axis of a `[sweep]`: 200 × 200 = 40 000 runs.
pub const MAX_SWEEP_POINTS_PER_AXIS: i64 = 200;
