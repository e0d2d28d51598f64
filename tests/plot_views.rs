//! Views: the projections of the side, front and top views are the closed forms of
//! docs/plotting.md, every view's axes are orthonormal and right-handed, the oblique
//! view turns continuously into the side and front views at its limits, and depth
//! intensity is linear from 1 (nearest) to 0.3 (farthest).

use hsm::model::Vec3;
use hsm::plot::view::{View, intensity};

const P: [f64; 3] = [0.3, -0.2, 0.7];

#[test]
fn side_front_and_top_views_are_the_closed_forms() {
    let p = Vec3::from(P);
    // Side: observer at -y, x to the right, z up, depth grows with y.
    let s = View::Side.projection();
    assert_eq!(s.page(&p), (0.3, 0.7));
    assert_eq!(s.depth(&p), -0.2);
    // Front: observer at +x, y to the right, z up, depth grows towards -x.
    let f = View::Front.projection();
    assert_eq!(f.page(&p), (-0.2, 0.7));
    assert_eq!(f.depth(&p), -0.3);
    // Top: observer at +z, x to the right, y up, depth grows downwards.
    let t = View::Top.projection();
    assert_eq!(t.page(&p), (0.3, -0.2));
    assert_eq!(t.depth(&p), -0.7);
    // Every view fades far lines (issue 17: the front view of the neck was a tangle).
    assert!(s.depth_cue && f.depth_cue && t.depth_cue);
    assert!(View::OBLIQUE.projection().depth_cue);
}

#[test]
fn every_view_has_orthonormal_right_handed_axes() {
    for v in [
        View::Side,
        View::Front,
        View::Top,
        View::OBLIQUE,
        View::Oblique {
            azimuth: -70.0,
            elevation: 55.0,
        },
    ] {
        let p = v.projection();
        let worst = [
            (p.right.norm() - 1.0).abs(),
            (p.up.norm() - 1.0).abs(),
            p.right.dot(&p.up).abs(),
            (p.right.cross(&p.up) - p.toward).norm(),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        assert!(worst < 1e-15, "{v:?}: {worst}");
        // The global vertical never points down the page.
        assert!(p.up.z >= 0.0, "{v:?}");
    }
}

#[test]
fn the_oblique_view_meets_the_side_and_front_views() {
    let p = Vec3::from(P);
    let side = View::Oblique {
        azimuth: 0.0,
        elevation: 0.0,
    }
    .projection();
    let front = View::Oblique {
        azimuth: 90.0,
        elevation: 0.0,
    }
    .projection();
    for (a, b) in [
        (side, View::Side.projection()),
        (front, View::Front.projection()),
    ] {
        let (ua, va) = a.page(&p);
        let (ub, vb) = b.page(&p);
        assert!((ua - ub).abs() < 1e-15 && (va - vb).abs() < 1e-15);
        assert!((a.depth(&p) - b.depth(&p)).abs() < 1e-15);
    }
    // 20 deg above: the top of a vertical unit segment rises cos(20 deg) on the page.
    let o = View::Oblique {
        azimuth: 35.0,
        elevation: 20.0,
    }
    .projection();
    let rise = o.page(&Vec3::z()).1;
    assert!((rise - 20f64.to_radians().cos()).abs() < 1e-15);
}

#[test]
fn views_parse_by_name_and_angles() {
    assert_eq!(View::parse("side").unwrap(), View::Side);
    assert_eq!(View::parse("Top").unwrap(), View::Top);
    assert_eq!(
        View::parse("oblique:-30:45").unwrap(),
        View::Oblique {
            azimuth: -30.0,
            elevation: 45.0
        }
    );
    let e = View::parse("oblique:10:90").unwrap_err();
    assert!(e.contains("|elevation| < 90"), "{e}");
    assert!(
        View::parse("iso")
            .unwrap_err()
            .contains("unknown view 'iso'")
    );
}

#[test]
fn depth_intensity_is_linear_between_near_and_far() {
    assert_eq!(intensity(1.0, 1.0, 3.0), 1.0);
    assert_eq!(intensity(3.0, 1.0, 3.0), 1.0 - 0.7);
    assert!((intensity(2.0, 1.0, 3.0) - 0.65).abs() < 1e-15);
    assert_eq!(
        intensity(9.0, 1.0, 3.0),
        1.0 - 0.7,
        "clamped beyond the far end"
    );
    assert_eq!(
        intensity(2.0, 2.0, 2.0),
        1.0,
        "a flat scene is drawn at full intensity"
    );
}
