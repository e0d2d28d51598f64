//! The figures docs/plotting.md shows for each command exist and decode at the size
//! the command draws by default (docs/plotting.md, default sizes: config 1400 x 1000,
//! sheet 300 per time + 60 by 380 per view + 60, animate 420 x 520 per view, requests
//! and history 1000 x 640), so a figure the page names cannot go missing or stale in
//! format.

use std::path::Path;

#[test]
fn every_figure_of_the_plotting_page_exists_at_its_default_size() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let page = std::fs::read_to_string(root.join("docs/plotting.md")).unwrap();
    let expected = [
        ("images/config_nbdl_neck_1635.png", (1400, 1000)),
        // Five times (the default count) in two views.
        (
            "images/sheet_nbdl_neck_1635.png",
            (300 * 5 + 60, 380 * 2 + 60),
        ),
        ("images/animate_nbdl_neck_1635.gif", (420, 520)),
        ("images/requests_nbdl_neck_1635/B10.ax.png", (1000, 640)),
    ];
    for (figure, size) in expected {
        assert!(
            page.contains(&format!("]({figure})")),
            "the page shows {figure}"
        );
        let img =
            image::open(root.join("docs").join(figure)).unwrap_or_else(|e| panic!("{figure}: {e}"));
        assert_eq!((img.width(), img.height()), size, "{figure}");
        // Not blank: a tenth of a percent of the pixels at least are not white.
        let rgb = img.to_rgb8();
        let inked = rgb.pixels().filter(|p| p.0 != [255, 255, 255]).count();
        assert!(
            inked * 1000 > rgb.len() / 3,
            "{figure}: {inked} inked pixels"
        );
    }
}
