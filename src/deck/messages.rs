//! The message catalogue: every diagnostic id with its one-line meaning and the
//! remedy the rendered diagnostic shows as `help`. docs/deck-format.md carries the
//! same table, row for row; tests/deck_errors.rs checks that every id here has a
//! docs row, a test case and a deck in tests/decks/malformed/.

/// Every diagnostic id with its one-line meaning and remedy. docs/deck-format.md
/// carries the same table.
pub const CODES: &[(&str, &str, &str)] = &[
    (
        "E001",
        "deck file cannot be read",
        "check the path and the file's permissions",
    ),
    (
        "E101",
        "bad real number",
        "write a number such as 1.5, -2., .5, 1.5E-3, 1.5D-3 or 1.5-3, with no blank inside",
    ),
    (
        "E102",
        "bad integer",
        "write digits only, with an optional sign; no decimal point or exponent",
    ),
    (
        "E103",
        "value runs across a field boundary",
        "keep each value inside its 10 columns, or write the card in free format with commas",
    ),
    (
        "E104",
        "text past the last column of a card",
        "fixed-column cards end at column 80; free-format (comma) cards and the cards of *PARAMETER and *INCLUDE at column 1000: move the text to a comment card or shorten it",
    ),
    (
        "E105",
        "tab character in a card",
        "replace tabs by blanks: columns are counted one character each",
    ),
    (
        "E106",
        "non-ASCII character in a data field",
        "data fields hold ASCII digits, signs, '.', E/D and blanks only",
    ),
    (
        "E107",
        "non-UTF-8 byte in a data field",
        "save the deck as ASCII or UTF-8 and retype the field",
    ),
    (
        "E108",
        "unknown header keyword",
        "use one of the keywords listed in docs/deck-format.md",
    ),
    (
        "E110",
        "data card before any header card",
        "put a header card such as *CONTROL before the data, or make the card a comment with '$'",
    ),
    (
        "E111",
        "header card not starting in column 1",
        "move the '*' to column 1",
    ),
    ("E112", "missing required field", "fill in the field"),
    (
        "E113",
        "value out of range",
        "give a value in the accepted range",
    ),
    ("E114", "missing card", "add the card the group requires"),
    (
        "E115",
        "missing *CONTROL group",
        "add a *CONTROL group with at least the end time",
    ),
    (
        "E116",
        "missing title card",
        "put the title text on the card after *TITLE",
    ),
    (
        "E117",
        "extra card in a group",
        "remove the card, or open the group it belongs to with its header",
    ),
    ("E118", "group given twice", "merge the two groups into one"),
    (
        "E119",
        "bad fixed-DOF code",
        "write six digits 0 or 1 (X Y Z RX RY RZ), e.g. 110111, or leave the field blank",
    ),
    (
        "E120",
        "text after the last field of the card",
        "remove it, or check the card layout",
    ),
    (
        "E130",
        "bad *PARAMETER card",
        "write NAME = expression (or I NAME = ... for an integer, R NAME = ... for a real), NAME a letter or _ then letters, digits or _, not pi or a function name",
    ),
    (
        "E131",
        "bad expression or parameter reference",
        "write numbers, parameter names (& optional), + - * / ^ and parentheses, sqrt sin cos tan exp log abs and pi; a field holds &NAME or -&NAME",
    ),
    (
        "E132",
        "unknown parameter",
        "define the name on a *PARAMETER card of the deck or of a file it includes, or correct its spelling",
    ),
    (
        "E133",
        "parameter defined twice",
        "keep one definition; to change a value for one run, use hsm run DECK --set NAME=VALUE",
    ),
    (
        "E134",
        "parameters defined in a cycle",
        "break the cycle: at least one of the parameters must be given without the others",
    ),
    (
        "E135",
        "real value where an integer is needed",
        "give the integer field an integer parameter (an integer-valued expression, or I NAME = ...), or the I parameter a whole-number value",
    ),
    (
        "E136",
        "division by zero in a parameter expression",
        "change the divisor, or the parameter it comes from",
    ),
    (
        "E137",
        "parameter expression has no finite value",
        "keep square roots and logarithms of positive values, and results within the range of real numbers",
    ),
    (
        "E138",
        "--set names a parameter the deck does not define",
        "check the name against the deck's *PARAMETER cards (names are not case-sensitive); an override only replaces a defined parameter",
    ),
    (
        "E139",
        "included file cannot be read",
        "check the path on the *INCLUDE card: it is relative to the folder of the file the card is in",
    ),
    (
        "E140",
        "file includes itself",
        "remove the *INCLUDE card that leads back to a file already being read",
    ),
    (
        "E141",
        "deck file larger than the size limit",
        "split the deck into files of at most 67108864 bytes (64 MiB) with *INCLUDE",
    ),
    (
        "E142",
        "line longer than the line length limit",
        "keep every line under 100000 bytes: cards end at column 80 (1000 in free format)",
    ),
    (
        "E143",
        "file ends inside a card (no line end after the last card)",
        "the file was probably cut short: copy it again whole, or end its last card with a line end",
    ),
    ("E144", "deck in UTF-16", "save the deck as ASCII or UTF-8"),
    (
        "E145",
        "more time steps than the step limit",
        "at most 100000000 steps: lengthen DT, shorten TEND, or (DT blank) correct the mass or stiffness that makes the critical step so short",
    ),
    (
        "E146",
        "more output instants than the output limit",
        "at most 10000000 instants per output: lengthen DTOUT, DTPRINT or DTPLOT, or shorten TEND",
    ),
    (
        "E147",
        "coordinate beyond the coordinate limit",
        "coordinates of magnitude at most 1E15 deck length units: check the exponent and the units",
    ),
    (
        "E148",
        "count above the count limit",
        "at most 1000000 (load steps, iterations, modes, frames)",
    ),
    (
        "E149",
        "curve with more points than the curve length limit",
        "at most 1000000 points per curve: resample the curve",
    ),
    (
        "E190",
        "unknown pulse shape in NPTS",
        "write the point count (>= 2) or a pulse shape: HALFSINE, HAVERSINE, TRIANGLE, TRAPEZOID, STEP or RAMP",
    ),
    (
        "E191",
        "pulse shape without a positive duration",
        "give DUR > 0 in the curve's abscissa unit; only a STEP may leave DUR blank, to be held for ever",
    ),
    (
        "E192",
        "pulse rise or fall time out of range",
        "give a TRIANGLE's RISE from 0 to DUR, or a TRAPEZOID's RISE and FALL >= 0 with RISE + FALL <= DUR",
    ),
    (
        "E193",
        "rise or fall time given for a shape that has none",
        "leave RISE and FALL blank: only TRIANGLE takes RISE, only TRAPEZOID takes RISE and FALL",
    ),
    (
        "E194",
        "linear extrapolation asked of a pulse shape",
        "leave EXTRAP blank or 0: a pulse is zero outside its duration, and a ramp or a held step keeps its end value",
    ),
    (
        "E195",
        "*FILTER names a pulse-shape curve",
        "filter tabulated (measured) curves only: a pulse shape is exact, so remove the *FILTER card",
    ),
    (
        "E201",
        "duplicate node id",
        "give every primary and secondary node its own id",
    ),
    ("E202", "duplicate curve id", "give every curve its own id"),
    (
        "E203",
        "duplicate spring id",
        "give every spring its own id",
    ),
    (
        "E204",
        "unknown node or spring id",
        "define the node (or spring) or correct the id",
    ),
    (
        "E205",
        "a primary node is required here",
        "give the id of a *PRIMARY NODE",
    ),
    (
        "E206",
        "spring joins a node to itself",
        "connect two different nodes",
    ),
    (
        "E207",
        "spring, link or muscle of zero initial length with blank free length",
        "move a node, or give the free length (it must then not be zero)",
    ),
    (
        "E208",
        "zero or negative mass on a body with free translations",
        "give a positive mass, or fix or prescribe all three translations",
    ),
    (
        "E209",
        "inertia tensor not positive definite on a body with free rotations",
        "give a positive definite tensor, or fix or prescribe all three rotations",
    ),
    (
        "E210",
        "curve abscissae not strictly increasing",
        "sort the points by abscissa and remove repeated abscissae",
    ),
    (
        "E211",
        "curve point count does not match the point cards",
        "make the count on the definition card equal to the points that follow",
    ),
    (
        "E212",
        "unknown curve id",
        "define the curve with *CURVE or correct the id",
    ),
    (
        "E213",
        "degree of freedom both fixed and prescribed",
        "remove the fixed flag or the prescribed motion",
    ),
    (
        "E214",
        "degree of freedom prescribed twice",
        "keep one prescribed motion per degree of freedom",
    ),
    (
        "E215",
        "negative stiffness, damping, modulus, area or inertia",
        "give a value >= 0",
    ),
    (
        "E216",
        "initial velocity given twice for a node",
        "keep one *INITIAL VELOCITY card per node",
    ),
    (
        "E217",
        "spring or disc degree of freedom has both a stiffness and a curve",
        "give either the stiffness (K, or the fit A+ B+ A- B-) or the curve LCID, not both",
    ),
    (
        "E218",
        "secondary node on a missing primary node",
        "define the primary node or correct the id",
    ),
    (
        "E219",
        "a secondary node is required here",
        "give the id of a *SECONDARY NODE",
    ),
    (
        "E220",
        "duplicate element id within a family",
        "give every beam, coupled spring, disc, link and muscle its own id within its group",
    ),
    ("E221", "duplicate frame id", "give every frame its own id"),
    (
        "E222",
        "unknown frame id",
        "define the frame with *FRAME, correct the id, or leave CID blank for the global axes",
    ),
    (
        "E223",
        "frame with a zero x axis, or a vector V zero or parallel to it",
        "give a non-zero x axis and a vector V in the x-y plane that is not along x",
    ),
    (
        "E224",
        "element with both nodes on one rigid body",
        "attach the element to nodes of two different bodies: a rigid body cannot deform it",
    ),
    (
        "E225",
        "beam of zero length",
        "move an end node: the beam's axis is the line from N1 to N2 at t = 0",
    ),
    (
        "E226",
        "beam section orientation missing or given twice",
        "give a reference node NREF, or leave NREF blank and give the vector VX VY VZ",
    ),
    (
        "E227",
        "beam orientation node at an end node's position",
        "choose a reference node off the beam's line",
    ),
    (
        "E228",
        "beam orientation parallel to the beam",
        "choose a reference node or vector off the beam's line, e.g. along the section's y axis",
    ),
    (
        "E229",
        "element without stiffness",
        "give the stiffness the element needs (E and A of a beam, K1 and K2 of a link, KSE or KLT of a muscle, a coefficient of a coupled spring)",
    ),
    (
        "E230",
        "coupled-spring stiffness or damping matrix not positive semi-definite",
        "reduce the coupling terms: the element would create energy along the eigenvector named",
    ),
    (
        "E231",
        "unknown disc degree of freedom",
        "name the degree of freedom: SHEAR_X, SHEAR_Y, AXIAL, LAT_FLEX, FLEXION, AXIAL_ROT (or X Y Z RX RY RZ)",
    ),
    (
        "E232",
        "disc degree of freedom given twice",
        "give each degree of freedom of a disc on one card",
    ),
    (
        "E240",
        "hydrodynamic element with a volume at t = 0 that is not positive",
        "order a hexahedron's nodes as LS-DYNA does (1-4 counter-clockwise seen from 5-8, 5-8 above 1-4); point a cylinder's normal from plate 1 towards plate 2",
    ),
    (
        "E241",
        "hydrodynamic hexahedron with all nodes on one rigid body",
        "put the nodes on at least two bodies (e.g. N1-N4 on the lower end plate, N5-N8 on the upper): a rigid body cannot change the volume",
    ),
    (
        "E242",
        "hydrodynamic cylinder without an axis",
        "give the plate normal NX NY NZ, or move the plate centres N1 and N2 apart",
    ),
    (
        "E243",
        "hydrodynamic cylinder with a zero plate normal",
        "give a non-zero normal NX NY NZ, or leave all three blank for the direction from N1 to N2",
    ),
    (
        "E250",
        "patch node count does not match its type",
        "give N1-N3 for TYPE 1 (plane) or 2 (triangle) and leave N4 blank; N1-N4 for TYPE 3 (quadrilateral)",
    ),
    (
        "E251",
        "surface patch nodes on more than one body",
        "put every patch node on one body (secondary nodes of it): the patch is rigid",
    ),
    (
        "E252",
        "surface patch without an area (collinear or coincident nodes)",
        "choose patch nodes at the corners of a patch with an area",
    ),
    (
        "E253",
        "quadrilateral patch not planar and convex",
        "give four coplanar nodes in order around a convex quadrilateral, or use two triangles",
    ),
    (
        "E254",
        "contact node on the patch's own body",
        "choose a node on another body: a rigid body cannot touch itself",
    ),
    (
        "E255",
        "penetration law given twice or not at all",
        "give K > 0 for a linear law or LCID (with SCALE) for a curve, not both",
    ),
    (
        "E256",
        "surface without contact cards",
        "add one card CID NODE per node that may touch the patch, or remove the surface",
    ),
    (
        "E260",
        "joint whose two nodes are not at one place at t = 0",
        "put node 2 where node 1 is (within 1e-6 of their distance from the origin): a joint is assembled at t = 0",
    ),
    (
        "E261",
        "joint with a rotational penalty KR that is not positive",
        "give KR > 0 (moment per radian) for a revolute, cylindrical, universal or welded joint",
    ),
    (
        "E270",
        "unknown solution mode on *CONTROL card 3",
        "write EXPLICIT (or leave MODE blank) for the explicit time integration, IMPLICIT for Newmark's implicit integration, RK (or RK45) for the error-controlled Runge-Kutta integration, STATIC for a static solution by load steps, or MODAL for the natural frequencies and mode shapes",
    ),
    (
        "E271",
        "MODE IMPLICIT without a time step DT",
        "give DT on *CONTROL card 1: the implicit step is chosen for accuracy, not from the explicit critical step",
    ),
    (
        "E272",
        "MODE RK with DTMIN not below DTMAX",
        "give a smallest step DTMIN below the largest step DTMAX on *CONTROL card 3, or leave either blank for its default",
    ),
    (
        "E281",
        "*FILTER names a curve that is not defined",
        "define the curve with *CURVE or correct LCID on the *FILTER card",
    ),
    (
        "E282",
        "filter class CFC not positive",
        "give the channel frequency class in Hz: 60, 180, 600, 1000 or another positive value",
    ),
    (
        "E283",
        "filter abscissa unit TUNIT missing or not positive",
        "give the seconds per curve abscissa unit (1 for s, 0.001 for ms): the deck never assumes seconds",
    ),
    (
        "E284",
        "curve sampled too coarsely for its filter class",
        "SAE J211-1 needs at least 10 samples per CFC hertz: choose a lower class, or give the curve (or DT) a finer step",
    ),
    (
        "E285",
        "curve filtered twice",
        "keep one *FILTER card per curve",
    ),
    (
        "E286",
        "cross section with no body on side A",
        "add a side card `A ID1 ..` after the *CROSS SECTION definition card, naming the bodies whose received loads are reported",
    ),
    (
        "E287",
        "cross section id defined twice",
        "give each *CROSS SECTION its own id",
    ),
    (
        "E288",
        "body named twice in a cross section's sides",
        "name each body once, on side A or on side B: the sides are disjoint sets",
    ),
    (
        "E289",
        "cross section whose side B is empty",
        "leave some body off side A (side B is every other body when no B card is given), or name side B's bodies",
    ),
    (
        "E290",
        "unknown criterion on a *CRITERIA card",
        "write UNITS, HIC15, HIC36, HIC, PEAK, A3MS, A3MSC, BRIC, NIJ, DRI or NIC in columns 1-10",
    ),
    (
        "E291",
        "criteria without the SI value of a model unit they need",
        "give a *CRITERIA card `UNITS TSEC LM FN` with the seconds, metres and newtons of one model unit, or *UNITS labels hsm recognises (s, ms; m, mm; N, kN)",
    ),
    (
        "E292",
        "Nij names a cross section that is not defined",
        "give the id of a *CROSS SECTION whose side A is the head and whose point is the occipital condyles",
    ),
    (
        "E293",
        "output interval too coarse for a criterion's filter class",
        "make DTOUT small enough (SAE J211-1 wants at least 10 samples per CFC hertz), or give the criterion another CFC (0: unfiltered)",
    ),
    (
        "E294",
        "*PLOT channel that the run does not write",
        "give a CSV channel name of the run (docs/output-format.md: B<id>.ry, S<id>.force, E.kinetic, BM<id>.axial_force, ...); the message lists the nearest ones",
    ),
    (
        "E298",
        "time step DT above the critical step estimate",
        "reduce DT below the estimate (hsm info prints it and the element that limits it), or leave DT blank so that the step follows DTFRAC x the estimate",
    ),
    (
        "W301",
        "spring between two nodes of the same body",
        "connect nodes of two different bodies: this spring never deforms",
    ),
    (
        "W302",
        "curve never used",
        "remove the curve or refer to it",
    ),
    (
        "W303",
        "missing *TITLE group",
        "add *TITLE and a title card",
    ),
    (
        "W304",
        "cards after *END ignored",
        "remove them or move *END",
    ),
    (
        "W305",
        "tab character in a comment card",
        "replace tabs by blanks",
    ),
    (
        "W306",
        "non-ASCII character in a comment or text field",
        "keep decks ASCII for portable listings",
    ),
    (
        "W307",
        "non-UTF-8 byte in a comment or text field",
        "save the deck as ASCII or UTF-8",
    ),
    (
        "W308",
        "slack on a spring that is not tension-only is ignored",
        "leave SLACK blank, or set ACTION to 1",
    ),
    (
        "W309",
        "initial velocity on a fixed degree of freedom is ignored",
        "leave the component blank or free the DOF",
    ),
    (
        "W310",
        "disc without any degree of freedom",
        "add a card per degree of freedom after the disc card, or remove the disc",
    ),
    (
        "W311",
        "hydrodynamic reference volume V0 differs from the volume at t = 0",
        "leave V0 blank for a fluid at zero pressure at t = 0; a V0 above the volume pre-pressurises it",
    ),
    (
        "W312",
        "hydrodynamic pressure curve not zero at zero compression",
        "start the pressure curve at (0, 0), or accept a fluid under pressure at V0",
    ),
    (
        "W313",
        "contact node starts behind its surface",
        "move the node in front of the patch at t = 0, or set SIDE 1 if the patch faces the other way",
    ),
    (
        "W314",
        "contact node listed twice on one surface",
        "list each node once per surface: its force counts twice",
    ),
    (
        "W315",
        "rotational penalty of a spherical joint is ignored",
        "leave KR and CR blank for a spherical joint",
    ),
    (
        "W316",
        "actuator with zero stiffness carries no force",
        "K > 0 for a leg that drives or holds; K = 0 is a free (unactuated) leg",
    ),
    (
        "W320",
        "filtered curve resampled to a uniform interval",
        "give equally spaced points, or DT for the interval wanted: the filter needs a uniform step",
    ),
    (
        "W321",
        "resampling interval DT of a uniform curve is not used",
        "leave DT blank for a uniformly spaced curve",
    ),
    (
        "W325",
        "cross section that no element crosses",
        "choose sides that some spring or element joins; as given the section reports zero throughout",
    ),
    (
        "W326",
        "GUNIT disagrees with the criteria's units",
        "make GUNIT standard gravity in the deck's units (9.80665 m/s^2, 9.80665E-3 mm/ms^2) or correct the UNITS card: accelerations in g use GUNIT",
    ),
];

/// The remedy text of an id, if the table has one.
pub fn remedy(id: &str) -> Option<&'static str> {
    CODES.iter().find(|c| c.0 == id).map(|c| c.2)
}
