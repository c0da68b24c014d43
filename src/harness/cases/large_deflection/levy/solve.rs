//! The static von Kármán solve of Levy's plate at one load of his tables.

use super::*;

/// The static solution at one load: the centre deflection and its linear value over h, and the
/// average membrane force of an edge over E h³/a² (Levy's "−p_x a²/(E h²)", the mean edge
/// stress over E h²/a²; 0 for movable edges); with the modal W and loads it solves, from which
/// the next load of a table continues.
pub(super) struct Solved {
    pub(super) w_center_over_h: f64,
    pub(super) linear_w_center_over_h: f64,
    pub(super) edge_tension: f64,
    pub(super) w_m: Vec<f64>,
    pub(super) load_pa: Vec<f64>,
}

/// The static von Kármán Newton solve of Levy's plate (a/h = [`A_OVER_H`], ν = `nu`) under
/// q a⁴/(E h⁴) = `p_bar`, on `per_direction` × `per_direction` odd modes: from zero in 8 load
/// increments, or continued from `previous` (the same plate at a smaller load) in one (with
/// the Newton step's backtracking; the values equal the 8-increment solve's to the digits shown).
pub(super) fn solve(
    edges: InplaneEdges,
    p_bar: f64,
    nu: f64,
    per_direction: u32,
    previous: Option<&Solved>,
) -> Result<Solved, HarnessError> {
    solve_with(
        edges,
        p_bar,
        nu,
        per_direction,
        previous.map(Start::Previous),
    )
}

/// Where a static solve starts: the solution at a smaller load (a load path), or a solution of
/// fewer modes at this very load (a guess its Newton iteration refines).
pub(super) enum Start<'a> {
    Previous(&'a Solved),
    Coarser(&'a Solved, u32),
}

pub(super) fn solve_with(
    edges: InplaneEdges,
    p_bar: f64,
    nu: f64,
    per_direction: u32,
    start: Option<Start>,
) -> Result<Solved, HarnessError> {
    let (e, h) = (200e9, 1e-3);
    let a = A_OVER_H * h;
    let plate = Plate::new(
        a,
        a,
        7850.0,
        Laminate {
            lamina: Lamina::isotropic(e, nu),
            ply_thickness_m: h,
            angles_deg: vec![0.0],
        },
        5.0 / 6.0,
    );
    let basis = plate.basis();
    let modes = odd_modes(per_direction);
    let stiffness: Vec<f64> = modes
        .iter()
        .map(|&m| plate.modal_stiffness_n_per_m3(m))
        .collect();
    let q = p_bar * e * h.powi(4) / a.powi(4);
    let load: Vec<f64> = modes
        .iter()
        .map(|&m| basis.uniform_load_coefficient(m) * q)
        .collect();
    let membrane = VonKarman::new(&basis, &plate.laminate.membrane_stiffness(), &modes, edges)
        .map_err(crate::simulate::SimulationError::from)?;
    let solution = match start {
        Some(Start::Previous(p)) => {
            static_response_from(&membrane, &stiffness, &load, (&p.w_m, &p.load_pa), 1)
        }
        Some(Start::Coarser(c, coarse_per_direction)) => {
            // The coarser solution's amplitudes on this mode set (the others 0), at this load.
            let coarse = odd_modes(coarse_per_direction);
            let guess: Vec<f64> = modes
                .iter()
                .map(|m| coarse.iter().position(|c| c == m).map_or(0.0, |k| c.w_m[k]))
                .collect();
            static_response_from(&membrane, &stiffness, &load, (&guess, &load), 1)
        }
        None => static_response(&membrane, &stiffness, &load),
    }
    .map_err(crate::simulate::SimulationError::from)?;
    let centre = |w: &[f64]| -> f64 {
        modes
            .iter()
            .zip(w)
            .map(|(&m, wi)| basis.shape(m, a / 2.0, a / 2.0) * wi)
            .sum::<f64>()
            / h
    };
    let linear: Vec<f64> = load.iter().zip(&stiffness).map(|(f, k)| f / k).collect();
    // The mean of Nx along an edge is the uniform part Nx0: the Airy part's F,yy integrates to
    // F,y at the corners, zero for its cosine series.
    let forces = membrane.forces_at(&membrane.force_tables(&[0.0], &[0.0]), &solution.w_m);
    Ok(Solved {
        w_center_over_h: centre(&solution.w_m),
        linear_w_center_over_h: centre(&linear),
        edge_tension: forces.uniform_n_per_m.0 / h * a * a / (e * h * h),
        w_m: solution.w_m,
        load_pa: load,
    })
}
