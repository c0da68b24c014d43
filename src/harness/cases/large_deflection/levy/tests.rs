use super::*;

/// A malformed row of the tables' file is refused with the file, the row and the value.
#[test]
fn a_malformed_row_of_levy_tables_names_file_row_and_value() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("literature")).unwrap();
    let header = "table,inplane_edges,p_bar,quantity,value,nu\n";
    for (row, needle) in [
        ("9,immovable,14.78,deflection,0.485,0.316", "\"deflection\""),
        (
            "6,movable,12.1,edge_tension,0.486,0.316",
            "\"edge_tension\"",
        ),
        ("9,clamped,14.78,w_center_over_h,0.485,0.316", "\"clamped\""),
        ("9,immovable,-1,w_center_over_h,0.485,0.316", "p_bar"),
    ] {
        std::fs::write(
            dir.path().join(TABLES_FILE),
            format!("{header}9,immovable,14.78,w_center_over_h,0.485,0.316\n{row}\n"),
        )
        .unwrap();
        let store = ReferenceStore::new(dir.path());
        let e = match levy_tables(&store, &mut CheckList::default()) {
            Err(e) => format!("{e:#}"),
            Ok(_) => panic!("{row}: accepted"),
        };
        assert!(
            e.contains("levy_1942_square_tables.csv") && e.contains(needle),
            "{row}: {e}"
        );
    }
}
