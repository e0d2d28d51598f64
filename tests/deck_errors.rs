//! The malformed-deck corpus (tests/decks/malformed): one deck per diagnostic
//! class, each the same small valid base deck with one defect. Every test
//! checks the exact id, line, column, group, field and message.

use hsm::deck::{
    Diagnostic, Loaded, Override, ReadOptions, Severity, read_bytes, read_file, read_file_opts,
    read_str,
};
use std::path::{Path, PathBuf};

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/decks/malformed")
        .join(format!("{name}.hsm"))
}

/// (deck, id, line, column, group, field, message)
type Case = (
    &'static str,
    &'static str,
    usize,
    usize,
    &'static str,
    &'static str,
    &'static str,
);

/// Corpus decks read with command-line overrides (`--set`), and the overrides.
const WITH_OVERRIDES: &[(&str, &[&str])] = &[("e138_override_unknown", &["K_LGE=2.5e6"])];

/// Reads a corpus deck as the catalogue tests do: with its overrides, if any.
fn read_corpus(name: &str) -> Result<Loaded, hsm::deck::DeckErrors> {
    let overrides = WITH_OVERRIDES
        .iter()
        .find(|(deck, _)| *deck == name)
        .map(|(_, o)| o.iter().map(|s| s.parse::<Override>().unwrap()).collect())
        .unwrap_or_default();
    read_file_opts(
        &corpus(name),
        &ReadOptions {
            overrides,
            ..ReadOptions::default()
        },
    )
}

const CASES: &[Case] = &[
    (
        "e142_line_too_long",
        "E142",
        11,
        1,
        "",
        "",
        "line of 100001 bytes, longer than the limit of 100000 (the line is skipped)",
    ),
    (
        "e143_cut_last_card",
        "E143",
        13,
        8,
        "",
        "",
        "the file ends inside this card: no line end after it, so the file may have been cut short and its last value cut with it",
    ),
    (
        "e144_utf16",
        "E144",
        1,
        1,
        "",
        "",
        "the deck is UTF-16 (little-endian) text, not ASCII or UTF-8: every other byte is 0",
    ),
    (
        "e145_too_many_steps",
        "E145",
        5,
        16,
        "*CONTROL",
        "DT",
        "time step 1.0000e-10 (DT from the deck) needs 1.0000e10 steps to TEND = 1.0000e0, more than the limit of 100000000: the step floor is TEND / 100000000 = 1.0000e-8",
    ),
    (
        "e146_too_many_outputs",
        "E146",
        5,
        43,
        "*CONTROL",
        "DTOUT",
        "DTOUT = 1.0000e-9 asks for 1.0000e9 output instants to TEND = 1.0000e0, more than the limit of 10000000 (and every step lands on one)",
    ),
    (
        "e147_coordinate_limit",
        "E147",
        9,
        17,
        "*PRIMARY NODE",
        "X",
        "coordinate 1e16 is beyond the limit of 1e15 in magnitude",
    ),
    (
        "e148_count_limit",
        "E148",
        6,
        8,
        "*CONTROL",
        "NSTEPS",
        "NSTEPS = 2000000 is above the limit of 1000000",
    ),
    (
        "e149_curve_too_long",
        "E149",
        15,
        14,
        "*CURVE",
        "NPTS",
        "NPTS = 2000000 is above the limit of 1000000 points",
    ),
    (
        "e101_bad_real",
        "E101",
        9,
        36,
        "*PRIMARY NODE",
        "Z",
        "`1.5.3` is not a real number",
    ),
    (
        "e101_embedded_blank",
        "E101",
        9,
        37,
        "*PRIMARY NODE",
        "Z",
        "blank inside the number `1 5` (blanks are not ignored)",
    ),
    (
        "e102_real_in_integer",
        "E102",
        12,
        8,
        "*SPRING",
        "ID",
        "integer field holds the real number `1.5` (it is not truncated)",
    ),
    (
        "e103_overflow",
        "E103",
        9,
        29,
        "*PRIMARY NODE",
        "Y",
        "`0.1.00000001` runs from field Y (columns 21-30) into field Z (columns 31-40)",
    ),
    (
        "e104_past_col80",
        "E104",
        13,
        85,
        "*SPRING",
        "",
        "text past column 80: `K`",
    ),
    (
        "e105_tab",
        "E105",
        13,
        11,
        "*SPRING",
        "",
        "tab character in a card (1 on this line); read as one blank each",
    ),
    (
        "e106_non_ascii",
        "E106",
        9,
        38,
        "*PRIMARY NODE",
        "Z",
        "non-ASCII character '−' in a data field",
    ),
    (
        "e107_non_utf8",
        "E107",
        9,
        40,
        "*PRIMARY NODE",
        "Z",
        "non-UTF-8 byte in a data field",
    ),
    (
        "e108_unknown_header",
        "E108",
        11,
        1,
        "",
        "",
        "unknown header keyword `*SPRINGS`; its cards are skipped",
    ),
    (
        "e110_data_before_header",
        "E110",
        2,
        10,
        "",
        "",
        "data card before any header card (this and the following data cards are skipped)",
    ),
    (
        "e111_header_not_col1",
        "E111",
        11,
        3,
        "",
        "",
        "header card starts in column 3 (read as a header)",
    ),
    (
        "e112_missing_field",
        "E112",
        5,
        1,
        "*CONTROL",
        "TEND",
        "missing required field TEND: the end time of the run, > 0",
    ),
    (
        "e113_out_of_range",
        "E113",
        5,
        27,
        "*CONTROL",
        "DTFRAC",
        "DTFRAC = 1.5 is not in (0, 1]",
    ),
    (
        "e114_missing_continuation",
        "E114",
        9,
        1,
        "*PRIMARY NODE",
        "",
        "primary node 2 has no inertia card (the group ends here)",
    ),
    (
        "e115_missing_control",
        "E115",
        2,
        1,
        "*CONTROL",
        "",
        "the deck has no *CONTROL group (end time and time step)",
    ),
    (
        "e116_missing_title_card",
        "E116",
        2,
        1,
        "*TITLE",
        "",
        "*TITLE is followed by no title card",
    ),
    (
        "e117_extra_card",
        "E117",
        8,
        8,
        "*CONTROL",
        "",
        "extra card in *CONTROL: *CONTROL has three cards",
    ),
    (
        "e118_group_twice",
        "E118",
        6,
        1,
        "*CONTROL",
        "",
        "*CONTROL given twice (first on line 4); this one is ignored",
    ),
    (
        "e119_bad_fixed_code",
        "E119",
        7,
        58,
        "*PRIMARY NODE",
        "FIXED",
        "fixed-DOF code `111` is not six digits 0 or 1",
    ),
    (
        "e120_text_after_last_field",
        "E120",
        13,
        47,
        "*SPRING",
        "",
        "text after the last field of the card (columns 41-80 must be blank)",
    ),
    (
        "e130_parameter_card",
        "E130",
        3,
        1,
        "*PARAMETER",
        "",
        "`K_L 100.` is not NAME = expression",
    ),
    (
        "e131_bad_expression",
        "E131",
        3,
        13,
        "*PARAMETER",
        "EXPRESSION",
        "bad expression `2*(50+`: the end of the expression is not expected there",
    ),
    (
        "e132_unknown_parameter",
        "E132",
        15,
        6,
        "*SPRING",
        "K",
        "unknown parameter K_LG",
    ),
    (
        "e133_parameter_twice",
        "E133",
        4,
        1,
        "*PARAMETER",
        "NAME",
        "parameter K_L defined twice (first at e133_parameter_twice.hsm:3); this one is ignored",
    ),
    (
        "e134_parameter_cycle",
        "E134",
        3,
        7,
        "*PARAMETER",
        "EXPRESSION",
        "parameter K_L depends on itself: K_L -> STIFF -> K_L (K_L at e134_parameter_cycle.hsm:3, STIFF at e134_parameter_cycle.hsm:4)",
    ),
    (
        "e135_real_parameter_in_integer",
        "E135",
        15,
        8,
        "*SPRING",
        "ID",
        "integer field holds the real parameter N2 = 2.5 (defined at e135_real_parameter_in_integer.hsm:4)",
    ),
    (
        "e136_division_by_zero",
        "E136",
        4,
        11,
        "*PARAMETER",
        "EXPRESSION",
        "division by zero: 100 / 0",
    ),
    (
        "e137_no_finite_value",
        "E137",
        3,
        12,
        "*PARAMETER",
        "EXPRESSION",
        "log(0) has no finite value",
    ),
    (
        "e138_override_unknown",
        "E138",
        0,
        0,
        "",
        "",
        "`--set K_LGE=2.5e6`: the deck defines no parameter K_LGE",
    ),
    (
        "e139_include_missing",
        "E139",
        3,
        1,
        "*INCLUDE",
        "",
        "the included file no_such_file.hsm does not exist",
    ),
    (
        "e140_include_cycle",
        "E140",
        3,
        1,
        "*INCLUDE",
        "",
        "`e140_include_cycle.hsm` includes itself: e140_include_cycle.hsm is already being read (e140_include_cycle.hsm:3 -> e140_include_cycle.hsm)",
    ),
    (
        "e190_unknown_pulse_shape",
        "E190",
        18,
        14,
        "*CURVE",
        "NPTS",
        "NPTS = `HALFSIN` is neither a point count nor a pulse shape",
    ),
    (
        "e191_pulse_duration",
        "E191",
        20,
        19,
        "*CURVE",
        "DUR",
        "DUR = 0: the pulse shape HALFSINE needs a duration > 0",
    ),
    (
        "e192_pulse_rise_fall",
        "E192",
        20,
        49,
        "*CURVE",
        "FALL",
        "RISE + FALL = 6 + 6 = 12 is longer than the trapezoid's duration DUR = 10",
    ),
    (
        "e193_pulse_parameter_not_used",
        "E193",
        20,
        39,
        "*CURVE",
        "RISE",
        "RISE = 5 given for the pulse shape HALFSINE, which has no rise time",
    ),
    (
        "e194_pulse_extrapolation",
        "E194",
        18,
        30,
        "*CURVE",
        "EXTRAP",
        "EXTRAP = 1 on the pulse shape HALFSINE: a pulse is zero outside its duration (a ramp and a held step keep their end value)",
    ),
    (
        "e195_filter_on_pulse_shape",
        "E195",
        22,
        10,
        "*FILTER",
        "LCID",
        "*FILTER names curve 5, the closed-form pulse shape HALFSINE: it is exact and has nothing to filter",
    ),
    (
        "e201_duplicate_node",
        "E201",
        15,
        10,
        "*SECONDARY NODE",
        "ID",
        "node id 2 is already defined on line 9",
    ),
    (
        "e202_duplicate_curve",
        "E202",
        20,
        10,
        "*CURVE",
        "LCID",
        "curve id 5 is already defined on line 17",
    ),
    (
        "e203_duplicate_spring",
        "E203",
        14,
        10,
        "*SPRING",
        "ID",
        "spring id 1 is already defined on line 12",
    ),
    (
        "e204_unknown_node",
        "E204",
        12,
        30,
        "*SPRING",
        "N2",
        "node 3 is not defined",
    ),
    (
        "e205_not_primary",
        "E205",
        17,
        10,
        "*PRESCRIBED MOTION",
        "NODE",
        "node 3 is a secondary node (it sits on primary node 2); a primary node is required here",
    ),
    (
        "e206_self_spring",
        "E206",
        12,
        30,
        "*SPRING",
        "N2",
        "spring joins node 2 to itself",
    ),
    (
        "e207_zero_length",
        "E207",
        17,
        41,
        "*SPRING",
        "L0",
        "nodes 3 and 2 coincide and L0 is blank: the spring has no direction",
    ),
    (
        "e208_zero_mass",
        "E208",
        9,
        49,
        "*PRIMARY NODE",
        "MASS",
        "node 2 has mass 0 and free translations",
    ),
    (
        "e209_inertia",
        "E209",
        10,
        1,
        "*PRIMARY NODE",
        "IXX-IZX",
        "node 2 has an inertia tensor that is not positive definite, and free rotations",
    ),
    (
        "e210_curve_abscissae",
        "E210",
        18,
        49,
        "*CURVE",
        "X3",
        "point 3 has abscissa 1 after 1 (point 2): abscissae must increase",
    ),
    (
        "e211_curve_count",
        "E211",
        17,
        20,
        "*CURVE",
        "NPTS",
        "NPTS = 3 but the cards that follow hold 2 points",
    ),
    (
        "e212_unknown_curve",
        "E212",
        15,
        40,
        "*PRESCRIBED MOTION",
        "LCID",
        "curve 6 is not defined",
    ),
    (
        "e213_fixed_and_prescribed",
        "E213",
        15,
        20,
        "*PRESCRIBED MOTION",
        "DOF",
        "DOF Z of node 1 is fixed (FIXED code on line 7) and prescribed",
    ),
    (
        "e214_prescribed_twice",
        "E214",
        16,
        20,
        "*PRESCRIBED MOTION",
        "DOF",
        "DOF Z of node 2 is already prescribed on line 15",
    ),
    (
        "e215_negative_stiffness",
        "E215",
        13,
        6,
        "*SPRING",
        "K",
        "negative stiffness K = -100",
    ),
    (
        "e216_velocity_twice",
        "E216",
        16,
        10,
        "*INITIAL VELOCITY",
        "NODE",
        "node 2 already has an initial velocity on line 15",
    ),
    (
        "e217_stiffness_and_curve",
        "E217",
        13,
        7,
        "*SPRING",
        "K",
        "spring has both K = 100 and curve LCID = 5",
    ),
    (
        "e218_secondary_missing_primary",
        "E218",
        15,
        20,
        "*SECONDARY NODE",
        "PID",
        "secondary node 3 sits on primary node 9, which is not defined",
    ),
    (
        "e219_not_secondary",
        "E219",
        15,
        20,
        "*OUTPUT",
        "ID1",
        "node 2 is a primary node; NODE lists secondary nodes (use BODY)",
    ),
    (
        "e220_duplicate_element",
        "E220",
        13,
        10,
        "*SOLID3",
        "ID",
        "viscoelastic link id 1 is already defined on line 12",
    ),
    (
        "e221_duplicate_frame",
        "E221",
        13,
        10,
        "*FRAME",
        "ID",
        "frame id 1 is already defined on line 12",
    ),
    (
        "e222_unknown_frame",
        "E222",
        12,
        40,
        "*SPRING6",
        "CID",
        "frame 7 is not defined",
    ),
    (
        "e223_degenerate_frame",
        "E223",
        12,
        41,
        "*FRAME",
        "VX-VZ",
        "frame 1: V = (2, 0, 0) is parallel to the x axis (1, 0, 0)",
    ),
    (
        "e224_same_body",
        "E224",
        14,
        30,
        "*SOLID3",
        "N2",
        "viscoelastic link 1 joins nodes 1 and 3, both on the body of primary node 1: it cannot deform",
    ),
    (
        "e225_zero_length_beam",
        "E225",
        14,
        30,
        "*BEAM",
        "N2",
        "beam 1: nodes 1 and 3 coincide at t = 0 (zero length)",
    ),
    (
        "e226_beam_orientation_missing",
        "E226",
        12,
        31,
        "*BEAM",
        "NREF-VZ",
        "beam 1 has no section orientation (NREF blank and V zero)",
    ),
    (
        "e227_orientation_at_node",
        "E227",
        12,
        40,
        "*BEAM",
        "NREF",
        "beam 1: reference node 2 is at an end node's position, it gives no direction",
    ),
    (
        "e228_orientation_parallel",
        "E228",
        12,
        41,
        "*BEAM",
        "VX-VZ",
        "beam 1: the section orientation (0, 0, 5) is parallel to the chord (0, 0, 1)",
    ),
    (
        "e229_no_stiffness",
        "E229",
        12,
        39,
        "*SOLID3",
        "K1",
        "K1 = 0 for the Kelvin spring: the element would creep without end",
    ),
    (
        "e230_not_positive_semidefinite",
        "E230",
        13,
        9,
        "*SPRING6",
        "K11-K66",
        "the stiffness matrix of coupled spring 1 is not positive semi-definite: its smallest eigenvalue is -8.541020e-1, along (-0.526, 0.851, 0.000, 0.000, 0.000, 0.000)",
    ),
    (
        "e231_unknown_dof",
        "E231",
        13,
        1,
        "*DISC",
        "DOF",
        "`FLEX` is not a degree of freedom of a disc",
    ),
    (
        "e232_dof_twice",
        "E232",
        14,
        1,
        "*DISC",
        "DOF",
        "degree of freedom flexion of disc 1 is already given on line 13",
    ),
    (
        "e240_fluid_volume_not_positive",
        "E240",
        12,
        20,
        "*HYDRODYNAMIC",
        "SHAPE",
        "hydrodynamic 1: its volume at t = 0 is -1e-3, not positive",
    ),
    (
        "e241_fluid_on_one_body",
        "E241",
        13,
        10,
        "*HYDRODYNAMIC",
        "N1-N8",
        "hydrodynamic 1: all eight nodes are on the body of primary node 2: its volume never changes",
    ),
    (
        "e242_fluid_cylinder_without_axis",
        "E242",
        15,
        20,
        "*HYDRODYNAMIC",
        "N2",
        "hydrodynamic 1: the plate centres coincide and NX NY NZ is blank: the cylinder has no axis",
    ),
    (
        "e243_fluid_zero_normal",
        "E243",
        13,
        31,
        "*HYDRODYNAMIC",
        "NX-NZ",
        "hydrodynamic 1: the plate normal is zero",
    ),
    (
        "e250_patch_node_count",
        "E250",
        16,
        59,
        "*SURFACE",
        "N4",
        "N4 given for a patch of three nodes (TYPE 1 plane or 2 triangle)",
    ),
    (
        "e251_patch_on_two_bodies",
        "E251",
        16,
        50,
        "*SURFACE",
        "N3",
        "surface 1: patch node 2 is not on the body of node 1 (primary node 1)",
    ),
    (
        "e252_patch_without_area",
        "E252",
        16,
        49,
        "*SURFACE",
        "N3",
        "surface 1: the patch nodes are collinear or coincide, the patch has no normal",
    ),
    (
        "e253_quadrilateral_not_convex",
        "E253",
        17,
        59,
        "*SURFACE",
        "N4",
        "surface 1: the quadrilateral patch is not planar and convex: it is not convex (or its nodes are not in order around it)",
    ),
    (
        "e254_contact_on_patch_body",
        "E254",
        18,
        19,
        "*SURFACE",
        "NODE",
        "surface 1: contact node 13 is on the patch's own body: it can never touch it",
    ),
    (
        "e255_law_twice",
        "E255",
        17,
        1,
        "*SURFACE",
        "K-LCID",
        "surface 1: give either K or LCID for the penetration law",
    ),
    (
        "e256_surface_without_contacts",
        "E256",
        17,
        6,
        "*SURFACE",
        "",
        "surface 1 has no contact card: nothing can touch it",
    ),
    (
        "e260_joint_nodes_apart",
        "E260",
        16,
        29,
        "*JOINT",
        "N2",
        "joint 1: nodes 11 and 22 are 1.000e-1 apart at t = 0",
    ),
    (
        "e261_joint_kr_not_positive",
        "E261",
        17,
        19,
        "*JOINT",
        "KR",
        "joint 1: KR = 0, its blocked rotations would be free",
    ),
    (
        "e286_cross_section_no_side_a",
        "E286",
        19,
        1,
        "*CROSS SECTION",
        "ID",
        "cross section 1 has no body on side A (the side whose received loads are reported)",
    ),
    (
        "e287_cross_section_id_twice",
        "E287",
        22,
        10,
        "*CROSS SECTION",
        "ID",
        "cross section id 1 is already defined on line 19",
    ),
    (
        "e288_cross_section_body_on_both_sides",
        "E288",
        21,
        30,
        "*CROSS SECTION",
        "ID2",
        "cross section 1: body 3 is on the other side too",
    ),
    (
        "e289_cross_section_side_b_empty",
        "E289",
        19,
        1,
        "*CROSS SECTION",
        "ID",
        "cross section 1: side A holds every body, so side B is empty",
    ),
    (
        "e290_criterion_unknown",
        "E290",
        17,
        1,
        "*CRITERIA",
        "NAME",
        "criterion `HIC16` is not known",
    ),
    (
        "e291_criteria_time_unit_unknown",
        "E291",
        15,
        1,
        "*CRITERIA",
        "",
        "the criteria need the model's time unit in seconds: the *UNITS time label `T` is not one hsm recognises and no UNITS card gives TSEC",
    ),
    (
        "e292_nij_section_undefined",
        "E292",
        17,
        20,
        "*CRITERIA",
        "SECTION",
        "cross section 5 is not defined",
    ),
    (
        "e293_criterion_cfc_too_high",
        "E293",
        17,
        21,
        "*CRITERIA",
        "CFC",
        "HIC15 filters its channels at CFC 1000 (the criterion's default class), which needs samples at 10000 Hz or more; the output interval DTOUT = 0.001 gives 1000 Hz",
    ),
    (
        "e294_plot_channel_unknown",
        "E294",
        17,
        1,
        "*PLOT",
        "CHANNEL",
        "*PLOT channel B2.rzz is not a channel of this run",
    ),
    (
        "e298_step_above_critical",
        "E298",
        5,
        18,
        "*CONTROL",
        "DT",
        "DT = 5.0000e-1 exceeds the critical step estimate 2.0000e-1 of the model at t = 0: the run would stop before its first step",
    ),
    (
        "w301_same_body",
        "W301",
        17,
        30,
        "*SPRING",
        "N2",
        "nodes 2 and 3 are on the same body (primary node 2): the spring never deforms",
    ),
    (
        "w302_unused_curve",
        "W302",
        15,
        10,
        "*CURVE",
        "LCID",
        "curve 5 is never used",
    ),
    (
        "w303_missing_title",
        "W303",
        2,
        1,
        "*TITLE",
        "",
        "the deck has no *TITLE group; the title is left empty",
    ),
    (
        "w304_after_end",
        "W304",
        15,
        1,
        "*END",
        "",
        "card after *END ignored (and every card after it)",
    ),
    (
        "w305_tab_in_comment",
        "W305",
        2,
        2,
        "",
        "",
        "tab character in a comment card",
    ),
    (
        "w306_non_ascii_title",
        "W306",
        3,
        15,
        "*TITLE",
        "TITLE",
        "non-ASCII character '°' in text",
    ),
    (
        "w307_non_utf8_comment",
        "W307",
        2,
        11,
        "",
        "",
        "non-UTF-8 byte in text (shown as U+FFFD)",
    ),
    (
        "w308_slack_ignored",
        "W308",
        12,
        58,
        "*SPRING",
        "SLACK",
        "SLACK acts only on a tension-only spring (ACTION 1); ignored",
    ),
    (
        "w309_velocity_on_fixed",
        "W309",
        15,
        19,
        "*INITIAL VELOCITY",
        "VX",
        "DOF X of node 1 is fixed: its initial velocity 1 is ignored",
    ),
    (
        "e270_unknown_mode",
        "E270",
        7,
        1,
        "*CONTROL",
        "MODE",
        "solution mode `DYNAMIC` is not known",
    ),
    (
        "e271_implicit_without_dt",
        "E271",
        5,
        11,
        "*CONTROL",
        "DT",
        "MODE IMPLICIT needs the time step DT",
    ),
    (
        "e272_rk_dtmin_above_dtmax",
        "E272",
        7,
        35,
        "*CONTROL",
        "DTMIN",
        "DTMIN = 0.001 is not below DTMAX = 0.0001",
    ),
    (
        "e281_filter_unknown_curve",
        "E281",
        22,
        10,
        "*FILTER",
        "LCID",
        "*FILTER names curve 6, which is not defined",
    ),
    (
        "e282_filter_class_not_positive",
        "E282",
        22,
        19,
        "*FILTER",
        "CFC",
        "CFC = 0: a channel frequency class is a positive number of hertz",
    ),
    (
        "e283_filter_unit_missing",
        "E283",
        22,
        21,
        "*FILTER",
        "TUNIT",
        "TUNIT is blank: the filter needs the curve's abscissa unit in seconds (the deck never assumes seconds)",
    ),
    (
        "e284_filter_sampling_too_coarse",
        "E284",
        22,
        17,
        "*FILTER",
        "CFC",
        "curve 5 is sampled at 2000 Hz (abscissa unit 0.001 s), too coarse for CFC 600, which needs at least 6000 Hz (10 x CFC, SAE J211-1)",
    ),
    (
        "e285_filter_curve_twice",
        "E285",
        23,
        10,
        "*FILTER",
        "LCID",
        "curve 5 is already filtered on line 22",
    ),
    (
        "w310_disc_without_dof",
        "W310",
        12,
        10,
        "*DISC",
        "",
        "disc 1 has no degree-of-freedom card: all six are free and it carries nothing",
    ),
    (
        "w311_fluid_prepressurised",
        "W311",
        12,
        67,
        "*HYDRODYNAMIC",
        "V0",
        "hydrodynamic 1: V0 = 2e-3 differs from its volume at t = 0, 1e-3: the fluid starts at compressive strain 5e-1",
    ),
    (
        "w312_fluid_curve_not_through_zero",
        "W312",
        12,
        40,
        "*HYDRODYNAMIC",
        "LCID",
        "hydrodynamic 1: pressure curve 1 is 1e5 at zero compression: the fluid is under pressure at V0",
    ),
    (
        "w313_contact_behind_patch",
        "W313",
        18,
        20,
        "*SURFACE",
        "NODE",
        "surface 1: contact node 2 starts 1.000e0 behind the patch: it is pushed out at once",
    ),
    (
        "w314_contact_node_twice",
        "W314",
        19,
        20,
        "*SURFACE",
        "NODE",
        "surface 1: node 2 is already a contact node of it (line 18): its force counts twice",
    ),
    (
        "w315_spherical_joint_kr",
        "W315",
        17,
        18,
        "*JOINT",
        "KR",
        "joint 1 is spherical: its rotations are free and KR is ignored",
    ),
    (
        "w316_free_actuator",
        "W316",
        17,
        9,
        "*ACTUATOR",
        "K",
        "actuator 1 has K = 0: it carries no force and only reports its length",
    ),
    (
        "w325_cross_section_not_crossed",
        "W325",
        19,
        1,
        "*CROSS SECTION",
        "ID",
        "cross section 1: no spring or element joins side A to side B; its loads are zero throughout",
    ),
    (
        "w320_filter_resampled",
        "W320",
        22,
        10,
        "*FILTER",
        "LCID",
        "curve 5's abscissae are not uniform: resampled linearly to an interval of 0.5 before filtering (5 points; the deck gave 5)",
    ),
    (
        "w321_filter_interval_unused",
        "W321",
        22,
        38,
        "*FILTER",
        "DT",
        "curve 5 is uniformly spaced: DT = 0.25 is not used",
    ),
    (
        "w326_criteria_gunit_disagrees",
        "W326",
        17,
        1,
        "*CRITERIA",
        "NAME",
        "GUNIT = 9.80665 on *CONTROL, but the criteria's units (1 time unit = 0.001 s, 1 length unit = 0.001 m) make standard gravity 0.00980665: accelerations in g would be off by a factor 0.001",
    ),
];

fn check(d: &Diagnostic, c: &Case) {
    let (name, id, line, column, group, field, message) = *c;
    // Messages naming another place of the corpus (a definition, an included file)
    // name it by the path the deck was read with: the corpus folder left out here.
    let folder = format!("{}/", corpus(name).parent().unwrap().display());
    assert_eq!(
        (
            d.id,
            d.line,
            d.column,
            d.group.as_str(),
            d.field.as_str(),
            d.message.replace(&folder, "").as_str()
        ),
        (id, line, column, group, field, message),
        "deck {name}"
    );
    assert!(
        d.file.ends_with(&format!("{name}.hsm")),
        "deck {name}: file {}",
        d.file
    );
    assert!(!d.expected.is_empty(), "deck {name}: no 'expected' text");
    assert!(!d.card_text.is_empty(), "deck {name}: no card text");
}

#[test]
fn every_error_deck_gives_exactly_its_error() {
    let mut seen = 0;
    for c in CASES.iter().filter(|c| c.1.starts_with('E')) {
        let e = read_corpus(c.0).expect_err(c.0);
        assert_eq!(e.errors.len(), 1, "deck {}: {e}", c.0);
        assert_eq!(e.errors[0].severity, Severity::Error);
        check(&e.errors[0], c);
        seen += 1;
    }
    assert_eq!(seen, 108);
}

#[test]
fn every_warning_deck_reads_with_exactly_its_warning() {
    let mut seen = 0;
    for c in CASES.iter().filter(|c| c.1.starts_with('W')) {
        let l = read_corpus(c.0).unwrap_or_else(|e| panic!("deck {}: {e}", c.0));
        assert_eq!(l.warnings.len(), 1, "deck {}: {:?}", c.0, l.warnings);
        assert_eq!(l.warnings[0].severity, Severity::Warning);
        check(&l.warnings[0], c);
        seen += 1;
    }
    assert_eq!(seen, 20);
}

#[test]
fn every_documented_id_has_a_corpus_deck() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/decks/malformed");
    for &(id, _, _) in hsm::deck::CODES {
        if matches!(id, "E001" | "E141") {
            // An unreadable file, and a file over 64 MiB: tested below.
            continue;
        }
        assert!(CASES.iter().any(|c| c.1 == id), "{id} has no case");
        let prefix = id.to_ascii_lowercase();
        let found = std::fs::read_dir(&dir).unwrap().any(|e| {
            e.unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with(&prefix)
        });
        assert!(found, "{id} has no corpus deck");
    }
    let docs =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/deck-format.md"))
            .unwrap();
    for &(id, _, _) in hsm::deck::CODES {
        assert!(
            docs.contains(&format!("| {id} |")),
            "{id} missing from the docs table"
        );
    }
}

#[test]
fn docs_table_rows_carry_the_codes_meaning_and_remedy() {
    let docs =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/deck-format.md"))
            .unwrap();
    for &(id, meaning, remedy) in hsm::deck::CODES {
        let row = format!("| {id} | {meaning} | {remedy} |");
        assert!(docs.contains(&row), "docs row differs from CODES: {row}");
    }
}

#[test]
fn several_errors_are_all_reported() {
    let e = read_file(&corpus("multiple_errors")).unwrap_err();
    let got: Vec<(&str, usize, usize, &str)> = e
        .errors
        .iter()
        .map(|d| (d.id, d.line, d.column, d.field.as_str()))
        .collect();
    assert_eq!(
        got,
        vec![
            ("E113", 5, 17, "DT"),
            ("E208", 9, 49, "MASS"),
            ("E204", 12, 30, "N2"),
            ("E215", 13, 6, "K"),
            ("E108", 14, 1, ""),
        ]
    );
    let text = e.to_string();
    assert!(
        text.ends_with("multiple_errors.hsm: 5 errors, 0 warnings"),
        "{text}"
    );
}

#[test]
fn rendered_diagnostic_has_the_caret_under_the_field() {
    let e = read_file(&corpus("e101_bad_real")).unwrap_err();
    let file = e.errors[0].file.clone();
    let want = format!(
        "error[E101]: `1.5.3` is not a real number
 --> {file}:9:36
  |
9 |          2        0.        0.     1.5.3        1.
  |                                    ^^^^^
  = card *PRIMARY NODE, field Z
  = expected: a real number, e.g. 1.5, -2., .5, 1.5E-3, 1.5D-3, 1.5-3, 2+4, or blank
  = help: write a number such as 1.5, -2., .5, 1.5E-3, 1.5D-3 or 1.5-3, with no blank inside
"
    );
    assert_eq!(e.errors[0].to_string(), want);
}

#[test]
fn unreadable_file_is_a_diagnostic() {
    let e = read_file(Path::new("/nonexistent/deck.hsm")).unwrap_err();
    assert_eq!(e.errors.len(), 1);
    assert_eq!(e.errors[0].id, "E001");
    assert_eq!(e.errors[0].file, "/nonexistent/deck.hsm");
    assert!(e.errors[0].message.starts_with("cannot read the deck file"));
}

const BASE: &str = "*TITLE
t
*CONTROL
       1.0
*PRIMARY NODE
         1        0.        0.        0.        1.
        1.        1.        1.
";

fn only_error(text: &str) -> Diagnostic {
    let e = read_str(text, "x.hsm").unwrap_err();
    assert_eq!(e.errors.len(), 1, "{e}");
    e.errors[0].clone()
}

#[test]
fn free_format_errors_point_at_the_segment() {
    let d = only_error(&format!("{BASE}*SECONDARY NODE\n5, 1, 1.0, 2..0, 3.0\n"));
    assert_eq!(
        (d.id, d.line, d.column, d.width, d.field.as_str()),
        ("E101", 9, 12, 4, "Y")
    );
    let d = only_error(&format!(
        "{BASE}*SECONDARY NODE\n5, 1, 1.0, 2.0, 3.0, 4.0\n"
    ));
    assert_eq!(
        (d.id, d.column, d.message.as_str()),
        ("E120", 22, "free-format card has more than 5 fields")
    );
}

#[test]
fn integer_and_id_rules() {
    let d = only_error(&format!("{BASE}*SECONDARY NODE\n         0         1\n"));
    assert_eq!(
        (d.id, d.field.as_str(), d.message.as_str()),
        ("E113", "ID", "id 0 out of range")
    );
    let d = only_error(&format!("{BASE}*SECONDARY NODE\n        1E         1\n"));
    assert_eq!(
        (d.id, d.message.as_str()),
        ("E102", "`1E` is not an integer")
    );
    let d = only_error(&format!("{BASE}*SECONDARY NODE\n                   1\n"));
    assert_eq!((d.id, d.field.as_str()), ("E112", "ID"));
}

#[test]
fn a_data_field_overflowing_the_last_field_is_an_overflow() {
    // TEND is field 1 of 6 (columns 1-60); a value running from column 60 into 61.
    let d = only_error(&format!(
        "*TITLE\nt\n*CONTROL\n       1.0{}1.0E-3\n",
        " ".repeat(48)
    ));
    assert_eq!(
        (d.id, d.line, d.column, d.field.as_str()),
        ("E103", 4, 59, "DTPLOT")
    );
}

#[test]
fn control_ranges() {
    for (card, field) in [
        ("      -1.0", "TEND"),
        ("       1.0       0.0", "DT"),
        ("       1.0                 0.", "DTFRAC"),
        ("       1.0                         -0.1", "DTPRINT"),
        (
            "       1.0                                      0.",
            "DTOUT",
        ),
    ] {
        let d = only_error(&format!("*TITLE\nt\n*CONTROL\n{card}\n"));
        assert_eq!((d.id, d.field.as_str()), ("E113", field), "card {card:?}");
    }
}

#[test]
fn non_utf8_bytes_in_a_title_are_a_warning() {
    let mut deck = b"*TITLE\nna\xefve\n*CONTROL\n       1.0\n".to_vec();
    deck.extend_from_slice(b"*PRIMARY NODE\n         1        0.        0.        0.        1.\n        1.        1.        1.\n");
    let l = read_bytes(&deck, "b.hsm").unwrap();
    assert_eq!(l.model.title, "na\u{FFFD}ve");
    assert_eq!(l.warnings.len(), 1);
    assert_eq!((l.warnings[0].id, l.warnings[0].column), ("W307", 3));
}

#[test]
fn header_rules() {
    // Lower case, underscores and extra blanks are accepted in keywords.
    let l = read_str(
        &BASE
            .replace("*PRIMARY NODE", "*primary_node")
            .replace("*CONTROL", "*Control  "),
        "h.hsm",
    )
    .unwrap();
    assert_eq!(l.model.bodies.len(), 1);
    // Cards of an unknown group are skipped, not reported again.
    let e = read_str(&format!("{BASE}*FOO BAR\n1.5.5\nxx\n"), "h.hsm").unwrap_err();
    assert_eq!(e.errors.len(), 1);
    assert_eq!(
        e.errors[0].message,
        "unknown header keyword `*FOO BAR`; its cards are skipped"
    );
}

#[test]
fn references_to_missing_things_in_every_group() {
    let d = only_error(&format!(
        "{BASE}*LOAD\n         7         1         1\n*CURVE\n1,2\n0,0,1,1\n"
    ));
    assert_eq!(
        (d.id, d.group.as_str(), d.field.as_str(), d.message.as_str()),
        ("E204", "*LOAD", "NODE", "node 7 is not defined")
    );
    let d = only_error(&format!("{BASE}*INITIAL VELOCITY\n         7        1.\n"));
    assert_eq!(
        (d.id, d.group.as_str(), d.line),
        ("E204", "*INITIAL VELOCITY", 9)
    );
    let d = only_error(&format!("{BASE}*OUTPUT\nSPRING             4\n"));
    assert_eq!(
        (d.id, d.field.as_str(), d.message.as_str()),
        ("E204", "ID1", "spring 4 is not defined")
    );
    let d = only_error(&format!("{BASE}*OUTPUT\nBODIES             1\n"));
    assert_eq!(
        (d.id, d.message.as_str()),
        ("E113", "output kind `BODIES` is unknown")
    );
    // A secondary node may sit on a primary node defined after it; not on a secondary node.
    let deck = format!("*SECONDARY NODE\n5,1,0,0,1\n{BASE}");
    assert!(read_str(&deck, "order.hsm").is_ok());
    let d = only_error(&format!("{BASE}*SECONDARY NODE\n5,6,0,0,1\n6,1,0,0,1\n"));
    assert_eq!((d.id, d.line, d.field.as_str()), ("E205", 9, "PID"));
}

/// E141: a deck file over the size limit is refused by its size, unread. The file is
/// sparse (set_len), so it takes no disk space.
#[test]
fn deck_file_over_256_mib_is_refused_unread() {
    let dir = std::env::temp_dir().join(format!("hsm-e141-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("huge.hsm");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(hsm::limits::MAX_DECK_BYTES + 1).unwrap();
    let e = read_file(&path).unwrap_err();
    assert_eq!(e.errors.len(), 1, "{e}");
    assert_eq!(e.errors[0].id, "E141");
    assert_eq!(
        e.errors[0].message,
        "the deck file has 67108865 bytes, more than the limit of 67108864"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
