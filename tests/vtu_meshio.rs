//! The VTU files of `hsm-plot paraview` (compressed, the default) read by an independent
//! reader, meshio (https://github.com/nschloe/meshio), when it is installed
//! (`pip install meshio`); skipped with a message otherwise. Checked: the points and
//! their count, the vertex and line cells, the displacement and velocity point fields and
//! the force cell field, and that the displacement of the first frame is zero.

use std::path::Path;
use std::process::Command;

#[test]
fn meshio_reads_the_compressed_vtu_files() {
    let probe = Command::new("python3")
        .args(["-c", "import meshio"])
        .output();
    if !probe.is_ok_and(|o| o.status.success()) {
        eprintln!("meshio not installed (pip install meshio): skipped");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("hsm-vtu-meshio-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let run = Command::new(env!("CARGO_BIN_EXE_hsm"))
        .arg("run")
        .arg("-q")
        .arg(root.join("decks/spring6_bushing.hsm"))
        .arg("-o")
        .arg(dir.join("run"))
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let plot = Command::new(env!("CARGO_BIN_EXE_hsm-plot"))
        .arg("-q")
        .arg("paraview")
        .arg(dir.join("run/spring6_bushing.hsp"))
        .arg("-o")
        .arg(dir.join("vtu"))
        .output()
        .unwrap();
    assert!(
        plot.status.success(),
        "{}",
        String::from_utf8_lossy(&plot.stderr)
    );
    let script = r#"
import glob, sys, meshio
files = sorted(glob.glob(sys.argv[1] + "/*.vtu"))
first = meshio.read(files[0])
last = meshio.read(files[-1])
types = sorted({c.type for c in last.cells})
print(len(files), last.points.shape[0], ",".join(types),
      "displacement" in last.point_data, "velocity" in last.point_data,
      "force" in last.cell_data, float(abs(first.point_data["displacement"]).max()),
      float(abs(last.point_data["displacement"]).max()))
"#;
    let o = Command::new("python3")
        .args(["-c", script])
        .arg(dir.join("vtu"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let f: Vec<&str> = out.split_whitespace().collect();
    eprintln!("meshio: {out}");
    assert!(f[0].parse::<usize>().unwrap() > 1, "{out}");
    assert!(f[1].parse::<usize>().unwrap() > 0, "{out}");
    assert!(f[2].contains("line") && f[2].contains("vertex"), "{out}");
    assert_eq!(&f[3..6], ["True", "True", "True"], "{out}");
    assert_eq!(f[6].parse::<f64>().unwrap(), 0.0, "{out}");
    assert!(f[7].parse::<f64>().unwrap() > 0.0, "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}
