//! The family registry: one table that gives every element family, the axial springs
//! included, its deck keyword, name, channel prefix, plot colour, plot-file records and
//! the way the solver evaluates it. Every list of families elsewhere (the solver's
//! families, the output layouts, the plot file's family check, the colours of
//! `hsm-plot`, the deck's keywords, the builder's chains, the listing's sections, the
//! counts of `hsm check`) is derived from `FamilyKind::ALL` and `FamilyKind::info`, or
//! is an exhaustive `match` over `FamilyKind`: a family missing from any of them is a
//! compile error, not a silent drop.
//!
//! The order of `ALL` is the order of every output: springs first (their own CSV and
//! plot records), then the families of `ElementFamily` in the order of `State::elements`,
//! elements.csv, the listing's tables and the plot file.

use super::family::ElementFamily;
use crate::model::{Model, NodeRef};

/// Builds a family's elements from the model; `point_of` gives a node's point index
/// (the solver's point set).
pub type Constructor = fn(&Model, &dyn Fn(NodeRef) -> usize) -> Box<dyn ElementFamily>;

/// How the solver evaluates a family.
#[derive(Clone, Copy)]
pub enum Evaluation {
    /// Through its own loop in the solver, not `ElementFamily`: the axial springs'
    /// tuned structure-of-arrays loop (`elements::spring::SpringGroup`).
    OwnLoop,
    /// As an `ElementFamily` built by this constructor.
    Family(Constructor),
}

/// The words of a family's records in the plot file (docs/plot-file.md): the header
/// record that lists one element, and the frame record that carries its values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlotRecords {
    pub header: &'static str,
    pub frame: &'static str,
}

/// Version 1's spring records: `spring <id> <end> <end>`, `s <id> <force>`.
pub const SPRING_RECORDS: PlotRecords = PlotRecords {
    header: "spring",
    frame: "s",
};

/// The records of a family in a `family` block: `element <id> <end> <end> ...`,
/// `e <prefix><id> <values>`.
pub const ELEMENT_RECORDS: PlotRecords = PlotRecords {
    header: "element",
    frame: "e",
};

/// Everything the program knows about a family by name.
#[derive(Clone, Copy)]
pub struct FamilyInfo {
    /// The deck keyword of its card group, normalised ("BEAM").
    pub keyword: &'static str,
    /// The group as diagnostics name it ("*BEAM").
    pub group: &'static str,
    /// Its name in the listing, elements.csv's layout and the plot file ("beam").
    pub name: &'static str,
    /// Prefix of its CSV channels ("BM" gives BM12.axial_force).
    pub prefix: &'static str,
    /// What `hsm check` counts ("beams"; a surface's elements are its contact pairs).
    pub counted: &'static str,
    /// Colour of its lines in `hsm-plot`'s pictures (red, green, blue): the
    /// colour-blind-safe palette of Okabe and Ito (Color Universal Design, 2008) for
    /// the common families, Paul Tol's muted scheme for the rest (docs/plotting.md).
    pub colour: [u8; 3],
    /// Its records in the plot file.
    pub plot: PlotRecords,
    pub evaluation: Evaluation,
}

/// Declares `FamilyKind` and `FamilyKind::ALL` from one list, so no variant can be
/// missing from `ALL`.
macro_rules! family_kinds {
    ($($(#[$doc:meta])* $kind:ident),+ $(,)?) => {
        /// An element family (the axial springs included).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum FamilyKind {
            $($(#[$doc])* $kind),+
        }

        impl FamilyKind {
            /// Number of families.
            pub const COUNT: usize = [$(FamilyKind::$kind),+].len();
            /// Every family, in the order of every output.
            pub const ALL: [FamilyKind; FamilyKind::COUNT] = [$(FamilyKind::$kind),+];
        }
    };
}

family_kinds! {
    /// Axial spring-dampers (`*SPRING`).
    Spring,
    /// Beams in convected coordinates (`*BEAM`).
    Beam,
    /// Six-degree-of-freedom coupled springs (`*SPRING6`).
    CoupledSpring,
    /// Curve-fit discs (`*DISC`).
    Disc,
    /// Three-parameter viscoelastic solids (`*SOLID3`).
    ViscoelasticLink,
    /// Enderle's muscles (`*MUSCLE`).
    Muscle,
    /// Fluid-filled volumes (`*HYDRODYNAMIC`).
    Hydrodynamic,
    /// Elastic surfaces and their contact pairs (`*SURFACE`).
    Surface,
    /// Penalty joints (`*JOINT`).
    Joint,
    /// Actuated legs (`*ACTUATOR`).
    Actuator,
}

/// One row of the table; `group` is "*" and the keyword.
macro_rules! row {
    ($keyword:literal, $name:literal, $prefix:literal, $counted:literal, $colour:expr, $plot:expr, $evaluation:expr) => {
        FamilyInfo {
            keyword: $keyword,
            group: concat!("*", $keyword),
            name: $name,
            prefix: $prefix,
            counted: $counted,
            colour: $colour,
            plot: $plot,
            evaluation: $evaluation,
        }
    };
}

/// An `Evaluation::Family` of family type `$family` (its `new(model, point_of)`).
macro_rules! family {
    ($family:ty) => {
        Evaluation::Family(|model, point_of| Box::new(<$family>::new(model, point_of)))
    };
}

impl FamilyKind {
    /// The family's row of the table.
    pub const fn info(self) -> FamilyInfo {
        use super::*;
        match self {
            FamilyKind::Spring => row!(
                "SPRING",
                "spring",
                "S",
                "springs",
                [86, 180, 233],
                SPRING_RECORDS,
                Evaluation::OwnLoop
            ),
            FamilyKind::Beam => row!(
                "BEAM",
                "beam",
                "BM",
                "beams",
                [230, 159, 0],
                ELEMENT_RECORDS,
                family!(beam::BeamFamily)
            ),
            FamilyKind::CoupledSpring => row!(
                "SPRING6",
                "spring6",
                "CS",
                "coupled springs",
                [204, 121, 167],
                ELEMENT_RECORDS,
                family!(coupled_spring::CoupledSpringFamily)
            ),
            FamilyKind::Disc => row!(
                "DISC",
                "disc",
                "DS",
                "discs",
                [0, 158, 115],
                ELEMENT_RECORDS,
                family!(disc::DiscFamily)
            ),
            FamilyKind::ViscoelasticLink => row!(
                "SOLID3",
                "solid3",
                "VL",
                "viscoelastic links",
                [153, 153, 51],
                ELEMENT_RECORDS,
                family!(viscoelastic_link::ViscoelasticLinkFamily)
            ),
            FamilyKind::Muscle => row!(
                "MUSCLE",
                "muscle",
                "MU",
                "muscles",
                [136, 34, 85],
                ELEMENT_RECORDS,
                family!(muscle::MuscleFamily)
            ),
            FamilyKind::Hydrodynamic => row!(
                "HYDRODYNAMIC",
                "hydrodynamic",
                "HY",
                "hydrodynamic elements",
                [51, 34, 136],
                ELEMENT_RECORDS,
                family!(hydrodynamic::HydrodynamicFamily)
            ),
            FamilyKind::Surface => row!(
                "SURFACE",
                "surface",
                "SF",
                "contact pairs",
                [110, 110, 110],
                ELEMENT_RECORDS,
                family!(surface::SurfaceFamily)
            ),
            FamilyKind::Joint => row!(
                "JOINT",
                "joint",
                "JT",
                "joints",
                [68, 170, 153],
                ELEMENT_RECORDS,
                family!(joint::JointFamily)
            ),
            FamilyKind::Actuator => row!(
                "ACTUATOR",
                "actuator",
                "AC",
                "actuators",
                [117, 112, 179],
                ELEMENT_RECORDS,
                family!(actuator::ActuatorFamily)
            ),
        }
    }

    /// The family's name ("beam").
    pub const fn name(self) -> &'static str {
        self.info().name
    }

    /// Its channel prefix ("BM").
    pub const fn prefix(self) -> &'static str {
        self.info().prefix
    }

    /// Its position in `ALL`.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Whether the solver evaluates it as an `ElementFamily` (every family but the
    /// springs).
    pub const fn is_element_family(self) -> bool {
        matches!(self.info().evaluation, Evaluation::Family(_))
    }

    /// The family of a normalised deck keyword ("BEAM").
    pub fn of_keyword(keyword: &str) -> Option<FamilyKind> {
        Self::ALL.into_iter().find(|k| k.info().keyword == keyword)
    }

    /// The family of a name ("beam").
    pub fn of_name(name: &str) -> Option<FamilyKind> {
        Self::ALL.into_iter().find(|k| k.info().name == name)
    }

    /// The families of `ElementFamily`, in the order of `ALL`.
    pub fn element_families() -> impl Iterator<Item = FamilyKind> {
        Self::ALL.into_iter().filter(|k| k.is_element_family())
    }
}

/// Number of `ElementFamily` families (every family but the springs).
pub const ELEMENT_FAMILY_COUNT: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < FamilyKind::COUNT {
        if FamilyKind::ALL[i].is_element_family() {
            n += 1;
        }
        i += 1;
    }
    n
};

/// The `ElementFamily` families in the order of `ALL`, as an array (for the tables
/// sized by it).
pub const ELEMENT_FAMILIES: [FamilyKind; ELEMENT_FAMILY_COUNT] = {
    let mut out = [FamilyKind::Beam; ELEMENT_FAMILY_COUNT];
    let (mut i, mut n) = (0, 0);
    while i < FamilyKind::COUNT {
        if FamilyKind::ALL[i].is_element_family() {
            out[n] = FamilyKind::ALL[i];
            n += 1;
        }
        i += 1;
    }
    out
};

/// `ALL[i].index() == i`, and keywords, names and prefixes are unique (checked when
/// the crate compiles).
const _: () = {
    const fn same(a: &str, b: &str) -> bool {
        let (a, b) = (a.as_bytes(), b.as_bytes());
        if a.len() != b.len() {
            return false;
        }
        let mut i = 0;
        while i < a.len() {
            if a[i] != b[i] {
                return false;
            }
            i += 1;
        }
        true
    }
    let mut i = 0;
    while i < FamilyKind::COUNT {
        let a = FamilyKind::ALL[i].info();
        assert!(FamilyKind::ALL[i].index() == i);
        let mut j = i + 1;
        while j < FamilyKind::COUNT {
            let b = FamilyKind::ALL[j].info();
            assert!(!same(a.keyword, b.keyword), "two families with one keyword");
            assert!(!same(a.name, b.name), "two families with one name");
            assert!(!same(a.prefix, b.prefix), "two families with one prefix");
            j += 1;
        }
        i += 1;
    }
};

/// The model's families of `ElementFamily`, in the order of `ALL`, each present only if
/// the model has elements of it. `point_of` gives a node's point index.
pub fn families(model: &Model, point_of: &dyn Fn(NodeRef) -> usize) -> Vec<Box<dyn ElementFamily>> {
    FamilyKind::ALL
        .into_iter()
        .filter_map(|k| match k.info().evaluation {
            Evaluation::Family(build) => Some(build(model, point_of)),
            Evaluation::OwnLoop => None,
        })
        .filter(|f| !f.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_family_builds_the_family_of_its_kind() {
        // An empty model: each constructor gives an empty family of its own name.
        let model = crate::builder::ModelBuilder::new("empty", 1.0, Some(1e-3)).build();
        for kind in FamilyKind::element_families() {
            let Evaluation::Family(build) = kind.info().evaluation else {
                unreachable!()
            };
            let f = build(&model, &|_| 0);
            assert_eq!(f.name(), kind.name());
            assert_eq!(f.prefix(), kind.prefix());
            assert!(f.is_empty());
        }
    }

    #[test]
    fn keywords_and_names_find_their_family() {
        for kind in FamilyKind::ALL {
            assert_eq!(FamilyKind::of_keyword(kind.info().keyword), Some(kind));
            assert_eq!(FamilyKind::of_name(kind.name()), Some(kind));
            assert_eq!(kind.info().group, format!("*{}", kind.info().keyword));
        }
        assert_eq!(FamilyKind::of_keyword("FRAME"), None);
        assert_eq!(ELEMENT_FAMILIES.len(), FamilyKind::COUNT - 1);
        assert!(!FamilyKind::Spring.is_element_family());
    }
}
