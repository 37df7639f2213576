//! The map pictures in the README (docs/figures/map-*.svg) are what `examples/paper/maps.sh`
//! draws with the current code: each is drawn again here and compared byte for byte.

mod common;

use common::{gallop, root};

// Protects the README's pictures from going stale: re-drawing the maps of Fig. 8 (sag,
// symmetric set) and Fig. 10 (theta0, CS2-like, d0 = 3 m) gives the committed SVG files;
// after a change that moves them, run `examples/paper/maps.sh` and copy the two files.
#[test]
fn the_readme_maps_are_fresh() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for (figure, args) in [
        (
            "map-fig8-sym-sag.svg",
            ["examples/paper/fig8-cs1-d6.18-sym.toml", "sag", "1.5", "15"],
        ),
        (
            "map-fig10-cs2-d3-theta0.svg",
            [
                "examples/paper/fig10-right-cs2-d3-theta-47.toml",
                "theta0_deg",
                "-60",
                "-30",
            ],
        ),
    ] {
        let out = dir.path().join(figure);
        let out_text = out.to_string_lossy().into_owned();
        let run = gallop(&[
            "map", args[0], "--vary", args[1], "--from", args[2], "--to", args[3], "--out",
            &out_text,
        ]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let drawn = std::fs::read(out.join("map.svg")).expect("map.svg");
        let committed = std::fs::read(root().join("docs/figures").join(figure)).expect(figure);
        assert!(
            drawn == committed,
            "docs/figures/{figure} is stale: run examples/paper/maps.sh and copy it"
        );
    }
}
