//! `capsize sgisc`: the command writes its files, its JSON is the
//! library's, every mode is reported at both levels, one condition can be
//! asked for, and bad input is one line on stderr with exit code 1.

use crate::common::{run, stderr, stdout};

fn ship() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/sgisc/box.toml").to_string()
}

#[test]
fn writes_every_file_and_the_json_is_the_librarys() {
    let out = std::env::temp_dir().join(format!("cli_sgisc_{}", std::process::id()));
    let o = run(&[
        "sgisc",
        &ship(),
        "--out",
        out.to_str().unwrap(),
        "-q",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["sgisc.json", "sgisc.md", "sgisc.html"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let printed: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sgisc.json")).unwrap()).unwrap();
    assert_eq!(printed, written);
    let path = std::path::PathBuf::from(ship());
    let file = capsize::ShipFile::read(&path).unwrap();
    let lib = capsize::sgisc::sgisc(&file, path.parent().unwrap(), None).unwrap();
    assert_eq!(written, serde_json::to_value(&lib).unwrap());
    let conditions = written["conditions"].as_array().unwrap();
    assert_eq!(conditions.len(), 2);
    let md = std::fs::read_to_string(out.join("sgisc.md")).unwrap();
    for c in conditions {
        let page = &c["page"];
        assert_eq!(page["modes"].as_array().unwrap().len(), 5);
        assert!(md.contains(c["name"].as_str().unwrap()));
    }
    // Every line not checked against the Circular is in the markdown, each
    // by the level that uses it.
    for u in written["unverified"].as_array().unwrap() {
        let u = u.as_str().unwrap();
        assert!(md.contains(u), "{u}");
    }
    if written["limiting"].is_object() && out.join("sgisc_limiting.png").is_file() {
        assert!(md.contains("sgisc_limiting.png"));
    }
}

#[test]
fn one_condition_csv_and_bad_input_is_one_line() {
    let out = std::env::temp_dir().join(format!("cli_sgisc_one_{}", std::process::id()));
    let o = run(&[
        "sgisc",
        &ship(),
        "--out",
        out.to_str().unwrap(),
        "-q",
        "--condition",
        "Light",
        "--csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = stdout(&o);
    // A header and two rows per mode.
    assert_eq!(csv.lines().count(), 1 + 10, "{csv}");
    assert!(csv.lines().skip(1).all(|l| l.starts_with("Light,")));
    let o = run(&[
        "sgisc",
        &ship(),
        "--out",
        out.to_str().unwrap(),
        "--condition",
        "Nope",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(e.contains("Loaded") && e.contains("Light"), "{e}");
    // A scatter table that does not exist, a negative speed.
    let dir = std::env::temp_dir().join(format!("cli_sgisc_bad_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(ship()).unwrap();
    for (bad, what) in [
        ("service_speed_kn = -3.0", "service_speed_kn"),
        ("scatter = \"missing.csv\"", "missing.csv"),
    ] {
        let t = text.replace("service_speed_kn = 10.0", bad);
        let p = dir.join("bad.toml");
        std::fs::write(&p, t).unwrap();
        let o = run(&[
            "sgisc",
            p.to_str().unwrap(),
            "--out",
            dir.join("o").to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(1), "{bad}");
        let e = stderr(&o);
        assert_eq!(e.trim().lines().count(), 1, "{e}");
        assert!(e.contains(what), "{e}");
        assert!(
            !dir.join("o").join("sgisc.json").exists(),
            "nothing half-written"
        );
    }
}
