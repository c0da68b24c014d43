//! The claims of the prose about Table 3.

use super::*;

/// The claims of the prose about Table 3.
pub(super) fn claim_checks(
    checks: &mut CheckList,
    rows: &[Row],
    plates: &Plates,
    paper: &Paper,
    stated_gap: &crate::harness::prose::ProseValue,
) -> Result<(), HarnessError> {
    let mut min_ratio = f64::INFINITY;
    let (mut err_orig, mut err_impr) = (Vec::new(), Vec::new());
    for row in rows {
        let f = frequencies(
            &plates.of(row, CfrpStacking::default(), Reading::default())?,
            &Fluid::SEA_WATER,
            row.mode,
        );
        min_ratio = min_ratio.min(f[1] / f[0]).min(f[2] / f[0]);
        err_orig.push((f[1] - row.water_numerical.value) / row.water_numerical.value);
        err_impr.push((f[2] - row.water_numerical.value) / row.water_numerical.value);
    }
    let halving = Claim::new(
        "Sec. 4.2",
        "the inclusion of water-added mass decreases the in-air natural frequencies to half or even more than half in some cases",
    );
    checks.add(
        Kind::Reproduction,
        "claim/added_mass_halves",
        Check {
            name: "water-added mass halves some in-air frequencies".into(),
            source: halving.cited(),
            computed: min_ratio,
            reference: 0.5,
            unit: "1".into(),
            relation: Relation::AtMost,
            tolerance: Tolerance::absolute(
                0.0,
                "a one-sided claim: the smallest in-water/in-air ratio must be ≤ 0.5",
            ),
            claim: Some(halving),
            ..Check::default()
        },
    );
    checks.add(Kind::Reproduction, "claim/improved_closer_to_lsdyna", Check {
        name: "improved added mass is closer to LS-DYNA/USA than Greenspon".into(),
        source: "Sec. 4.2: \"using the improved formulation of water-added mass, Eq. (28), could bring an improvement to the natural frequencies\"; RMS relative error against the 16 numerical in-water frequencies".into(),
        computed: rms_and_max(&err_impr).0,
        reference: rms_and_max(&err_orig).0,
        unit: "1".into(),
        relation: Relation::AtMost,
        tolerance: Tolerance::absolute(0.0, "a one-sided claim: RMS error with Eq. (28) must not exceed that with Eq. (26)"),
        claim: Some(Claim::new(
            "Sec. 4.2",
            "using the improved formulation of water-added mass, Eq. (28), could bring an improvement to the natural frequencies of the steel and composite plates",
        )),
        ..Check::default()
    });
    // "LS-DYNA ... larger water-added mass ... relative error of about 12% for mode [1,1]" (thick
    // CFRP): the added mass LS-DYNA implies, from its own in-air and in-water frequencies.
    let fundamental = Mode { m: 1, n: 1 };
    let thick_cfrp_11 = rows
        .iter()
        .find(|r| r.is_cfrp() && r.a_over_h == "17" && r.mode == fundamental)
        .ok_or_else(|| InputError::Malformed {
            file: FILE.into(),
            message: "no row cfrp a/h = 17 [1,1]".into(),
        })?;
    let cfrp_thick = paper.cfrp_plate(paper::THICK_SIDE_M, CfrpStacking::default());
    let ms = cfrp_thick.areal_mass_kg_per_m2();
    let (air, water) = (
        thick_cfrp_11.air_numerical.value,
        thick_cfrp_11.water_numerical.value,
    );
    let mf_lsdyna = ms * ((air / water).powi(2) - 1.0);
    let mf_greenspon =
        cfrp_thick.added_mass_kg_per_m2(&Fluid::SEA_WATER, fundamental, AddedMassModel::Greenspon);
    let gap = (mf_lsdyna - mf_greenspon) / mf_lsdyna * 100.0;
    let frequency_gap =
        (thick_cfrp_11.water_original.value - water) / thick_cfrp_11.water_original.value;
    let frequency_rounding_pp = 100.0
        * (thick_cfrp_11.water_numerical.half_unit / thick_cfrp_11.water_original.value
            + water / thick_cfrp_11.water_original.value.powi(2)
                * thick_cfrp_11.water_original.half_unit);
    checks.add(Kind::Reproduction, "claim/lsdyna_above_greenspon", Check {
        name: "LS-DYNA/USA added mass above Greenspon, thick CFRP [1,1]".into(),
        source: format!(
            "{}; LS-DYNA's added mass inferred from Table 3 as ms((f_air/f_water)² − 1) with its numerical frequencies",
            stated_gap.source()
        ),
        computed: gap,
        reference: stated_gap.si(1.0),
        unit: "%".into(),
        tolerance: Tolerance::absolute(1.0, "stated \"about 12%\": ±1 unit of the last digit"),
        expected: Expected::KnownDiscrepancy {
            cause: format!(
                "12 % is the in-water frequency discrepancy of Table 3 for this mode (({} − {})/{} = {:.0} %); the added-mass gap the same table implies is about {:.0} %",
                thick_cfrp_11.water_original.as_printed(),
                thick_cfrp_11.water_numerical.as_printed(),
                thick_cfrp_11.water_original.as_printed(),
                100.0 * frequency_gap,
                gap
            ),
            // The stated 12 % is the frequency discrepancy (cause): computed − stated is the
            // added-mass gap minus the frequency gap of the same printed row, within the stated
            // value's last digit and the frequencies' rounding.
            band: crate::harness::compare::Band::absolute(
                gap - 100.0 * frequency_gap - 1.0 - frequency_rounding_pp,
                gap - 100.0 * frequency_gap + 1.0 + frequency_rounding_pp,
                "the stated value is the row's in-water frequency discrepancy (computed from its printed frequencies), not the added-mass gap: computed − stated = added-mass gap − frequency gap, ± the stated value's last digit and the frequencies' rounding",
            ),
        },
        claim: Some(Claim::new(
            "Sec. 3.3",
            "LS-DYNA/USA (DAA1) is found to have a larger water-added mass compared to the water-added mass given by (Greenspon 1961), with a relative error of about 12% for mode [1,1]",
        )),
        ..Check::default()
    });
    Ok(())
}
