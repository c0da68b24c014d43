//! Leissa (1969), Eq. (4.20): the classical closed form of the simply-supported plate, on a very thin plate.

use super::*;

/// Leissa prints λ to four decimals.
const LEISSA_HALF_UNIT: f64 = 5e-5;
/// Leissa's aspect ratios a/b (Leissa 1973) and the first modes compared at each.
const LEISSA_ASPECT_RATIOS: [f64; 5] = [0.4, 2.0 / 3.0, 1.0, 1.5, 2.5];
const LEISSA_MODES: [(u32, u32); 4] = [(1, 1), (1, 2), (2, 1), (2, 2)];
/// a/h of the plate compared with the classical closed form: FSDT's shear correction to λ is
/// then of order (h/a)²·λ ≈ 1e-8 relative, far below Leissa's last digit.
const THIN_A_OVER_H: f64 = 1e5;

pub(super) fn leissa(checks: &mut CheckList) -> Section {
    let (e, nu, rho) = (200e9, 0.3, 7800.0);
    let a = 1.0;
    let h = a / THIN_A_OVER_H;
    let d = e * h.powi(3) / (12.0 * (1.0 - nu * nu));
    let mut table = Table::new(&[
        "a/b",
        "(m, n)",
        "λ exact",
        "λ FSDT, a/h = 1e5",
        "difference",
    ]);
    for ratio in LEISSA_ASPECT_RATIOS {
        let plate = Plate::new(
            a,
            a / ratio,
            rho,
            Laminate::isotropic(e, nu, h),
            PAPER_SHEAR_CORRECTION,
        );
        for (m, n) in LEISSA_MODES {
            let exact = PI * PI * ((m * m) as f64 + ratio * ratio * (n * n) as f64);
            let omega = 2.0 * PI * plate.frequency_in_air_hz(Mode { m, n });
            let ours = omega * a * a * (rho * h / d).sqrt();
            checks.add(Kind::Verification, format!("leissa/a_b_{}/mode_{m}_{n}", sig(ratio, 3)), Check {
                name: format!("Leissa a/b = {} ({m},{n}): λ = ωa²√(ρh/D)", sig(ratio, 3)),
                source: "exact solution: Leissa (1969) Eq. (4.20), λ = π²(m² + (a/b)²n²), the simply-supported classical plate (tabulated at these a/b by Leissa 1973)".into(),
                computed: ours,
                reference: exact,
                unit: "1".into(),
                tolerance: Tolerance::absolute(
                    LEISSA_HALF_UNIT,
                    "Leissa prints λ to four decimals; at a/h = 1e5 FSDT's shear correction is ≈ 1e-8 of λ",
                ),
                ..Check::default()
            });
            table.row(vec![
                sig(ratio, 3),
                format!("({m},{n})"),
                format!("{exact:.4}"),
                format!("{ours:.4}"),
                sig(ours - exact, 2),
            ]);
        }
    }
    Section::new(
        "Classical closed form (Leissa 1969) on a very thin plate",
        vec![Block::Table(table)],
    )
}
