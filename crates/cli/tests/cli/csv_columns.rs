//! Every CSV the CLI writes comes from a library record type: its header is
//! the record's serde field names in their order (taken here from the
//! record's JSON, not typed again), every row is as wide as the header, and
//! each cell is the value the command's JSON holds, bit for bit (an empty
//! cell where the JSON has `null`).

use crate::common::{ok, run, scratch, stderr};
use capsize::CapsizeDiagram;
use capsize::diagram::DimensionalDiagram;
use capsize::hydro::free_trim::AzimuthScan;
use capsize::hydro::{Axis, FreeTrimCurve, FreeTrimRow, GzCurve, GzRow, HydrostaticsRow};
use capsize::in_wave::basin::ParamBasinCell;
use capsize::in_wave::{AmplitudeRow, WaveGzRow};
use capsize::roll::basin::BasinCell;
use capsize::roll::integrity::IntegrityPoint;
use capsize::roll::melnikov::MelnikovPoint;
use capsize::roll::poincare::SectionPoint;
use capsize::roll::response::ResponsePoint;
use capsize::roll::solve::SolutionSample;
use capsize::roll::sweep::SweepRow;
use capsize::seas::CellAnswer;
use capsize::spec::stability::KnTableRow;
use serde::Serialize;
use serde_json::Value;
use std::path::Path;

const BOX: &str = "box:L=40,B=10,D=8";

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("JSON")
}

/// A record's field names in the order serde writes them: the keys of its
/// JSON value, ordered by where `"key":` first appears in its JSON text.
fn fields_of<T: Serialize>(record: &T) -> Vec<String> {
    let text = serde_json::to_string(record).unwrap();
    let Value::Object(m) = serde_json::to_value(record).unwrap() else {
        panic!("not a record: {text}");
    };
    let mut keys: Vec<(usize, String)> = m
        .keys()
        .map(|k| (text.find(&format!("\"{k}\":")).unwrap(), k.clone()))
        .collect();
    keys.sort();
    keys.into_iter().map(|(_, k)| k).collect()
}

/// A CSV (comment lines `#` skipped) as its header and rows, every row as
/// wide as the header (no field here holds a comma).
fn table(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<String> = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    for r in &rows {
        assert_eq!(r.len(), header.len(), "{r:?} against {header:?}");
    }
    (header, rows)
}

/// The CSV's header is `fields` and it has `n` rows.
fn shaped(text: &str, fields: &[String], n: usize) -> Vec<Vec<String>> {
    let (header, rows) = table(text);
    assert_eq!(&header, fields, "{text}");
    assert_eq!(rows.len(), n, "{text}");
    rows
}

/// A cell holds `v`: empty for `null`, the same bits for a number, the
/// same text for a bool or a string.
fn same(cell: &str, v: &Value, what: &str) {
    match v {
        Value::Null => assert_eq!(cell, "", "{what}"),
        Value::Bool(b) => assert_eq!(cell, b.to_string(), "{what}"),
        Value::String(s) => assert_eq!(cell, s, "{what}"),
        Value::Number(n) => {
            let c: f64 = cell
                .parse()
                .unwrap_or_else(|_| panic!("{what}: {cell:?} is not a number"));
            assert_eq!(c.to_bits(), n.as_f64().unwrap().to_bits(), "{what}: {cell}");
        }
        _ => panic!("{what}: a leaf expected, got {v}"),
    }
}

/// The CSV is `records`, row by row and field by field.
fn rows_are<T: Serialize>(text: &str, records: &[T]) {
    assert!(!records.is_empty());
    let fields = fields_of(&records[0]);
    let rows = shaped(text, &fields, records.len());
    for (i, (row, r)) in rows.iter().zip(records).enumerate() {
        let v = serde_json::to_value(r).unwrap();
        for (cell, f) in row.iter().zip(&fields) {
            same(cell, &v[f], &format!("row {i} {f}"));
        }
    }
}

/// A cell compared with a JSON value, a bool written as 0/1.
fn flag(cell: &str, v: &Value) {
    assert_eq!(cell, if v.as_bool().unwrap() { "1" } else { "0" });
}

#[test]
fn hydrostatics_gz_kn_and_scan_tables_are_their_records() {
    let cols = fields_of(&HydrostaticsRow {
        draft_m: Some(1.0),
        volume_m3: 0.0,
        displacement_t: 0.0,
        lcb_m: 0.0,
        kb_m: 0.0,
        waterplane_area_m2: 0.0,
        lcf_m: 0.0,
        bmt_m: 0.0,
        bml_m: 0.0,
        km_m: 0.0,
        tpc_t_per_cm: 0.0,
        wetted_surface_m2: 0.0,
        gmt_m: None,
        mct1cm_tm_per_cm: None,
        c_b: None,
        c_m: None,
        c_p: None,
        c_wp: None,
    });
    for kg in [Some("3"), None] {
        let mut args = vec!["hydrostatics", BOX, "--drafts", "1:7:1.5"];
        if let Some(kg) = kg {
            args.extend(["--kg", kg]);
        }
        let js = json(&ok(&[args.as_slice(), &["--json"]].concat()));
        let js = js.as_array().unwrap();
        let rows = shaped(
            &ok(&[args.as_slice(), &["--csv"]].concat()),
            &cols,
            js.len(),
        );
        for (row, h) in rows.iter().zip(js) {
            let col = |name: &str| &row[cols.iter().position(|c| c == name).unwrap()];
            for name in ["draft_m", "volume_m3", "bmt_m", "km_m", "gmt_m"] {
                same(col(name), &h[name], name);
            }
            same(col("lcb_m"), &h["cob_m"][0], "lcb_m");
            same(col("kb_m"), &h["cob_m"][2], "kb_m");
            same(col("lcf_m"), &h["cof_m"][0], "lcf_m");
            same(col("c_wp"), &h["form"]["c_wp"], "c_wp");
            // Without KG, GM_T is absent: an empty cell.
            assert_eq!(col("gmt_m").is_empty(), kg.is_none());
        }
    }

    // The GZ curve: its rows from the printed JSON through the library.
    let gz = [
        "gz", BOX, "--volume", "2000", "--kg", "3", "--heels", "0:90:10",
    ];
    let curve: GzCurve = serde_json::from_str(&ok(&[gz.as_slice(), &["--json"]].concat())).unwrap();
    let text = ok(&[gz.as_slice(), &["--csv"]].concat());
    rows_are(&text, &curve.rows());
    assert_eq!(
        fields_of(&GzRow {
            heel_deg: 0.0,
            gz_m: 0.0,
            trim_deg: 0.0,
            ld_mrad: 0.0,
            le_m: 0.0,
            bz_m: 0.0
        }),
        table(&text).0
    );

    // Free-trim curves of every axis: one table led by the axis.
    let all = [
        "gz", BOX, "--volume", "2000", "--kg", "3", "--heels", "0:30:10", "--axis", "all",
    ];
    let curves: Vec<FreeTrimCurve> =
        serde_json::from_str(&ok(&[all.as_slice(), &["--json"]].concat())).unwrap();
    let text = ok(&[all.as_slice(), &["--csv"]].concat());
    let rows: Vec<FreeTrimRow> = curves.iter().flat_map(|c| c.rows(true)).collect();
    rows_are(&text, &rows);
    let mut one = rows[0];
    one.axis = Some(Axis::X);
    assert_eq!(table(&text).0, fields_of(&one));
    assert_eq!(table(&text).0[0], "axis");
    for (row, r) in table(&text).1.iter().zip(&rows) {
        assert_eq!(row.last().unwrap(), if r.balanced == 1 { "1" } else { "0" });
    }
    // One axis: no axis column.
    let z = [
        "gz", BOX, "--volume", "2000", "--kg", "3", "--heels", "0:60:10", "--axis", "z",
    ];
    let curve: FreeTrimCurve =
        serde_json::from_str(&ok(&[z.as_slice(), &["--json"]].concat())).unwrap();
    rows_are(
        &ok(&[z.as_slice(), &["--csv"]].concat()),
        &curve.rows(false),
    );

    // KN: V, then a column per heel named by the heel as given.
    let kn = ["kn", BOX, "--volumes", "1000,2000", "--heels", "0:60:15"];
    let js = json(&ok(&[kn.as_slice(), &["--json"]].concat()));
    let heels: Vec<f64> = serde_json::from_value(js["heels_deg"].clone()).unwrap();
    let cols = fields_of(&KnTableRow {
        volume_m3: 0.0,
        kn_m: heels.iter().map(|&h| (h, 0.0)).collect(),
    });
    assert_eq!(cols[1], "kn_0_deg_m");
    assert_eq!(cols[3], "kn_30_deg_m");
    let curves = js["curves"].as_array().unwrap();
    let rows = shaped(
        &ok(&[kn.as_slice(), &["--csv"]].concat()),
        &cols,
        curves.len(),
    );
    for (row, c) in rows.iter().zip(curves) {
        same(&row[0], &c["volume_m3"], "volume_m3");
        for j in 0..heels.len() {
            same(&row[j + 1], &c["kn_m"][j], "kn");
        }
    }

    // The azimuth scan: its parallel arrays, the trim first, in field order.
    let scan = [
        "scan", BOX, "--volume", "2000", "--kg", "3", "--heel", "30", "--steps", "36",
    ];
    let js = json(&ok(&[scan.as_slice(), &["--json"]].concat()));
    let n = js["trim_deg"].as_array().unwrap().len();
    // The field order of the library's scan (the printed JSON sorts keys).
    let order = fields_of(&AzimuthScan {
        heel_deg: 0.0,
        trim_deg: vec![0.0; n],
        le_m: vec![0.0; n],
        gz_m: vec![0.0; n],
        ld_mrad: vec![0.0; n],
        roots: Vec::new(),
    });
    let arrays: Vec<String> = order
        .into_iter()
        .filter(|k| {
            js[k]
                .as_array()
                .is_some_and(|a| a.len() == n && a.iter().all(Value::is_number))
        })
        .collect();
    assert_eq!(arrays, ["trim_deg", "le_m", "gz_m", "ld_mrad"]);
    let rows = shaped(&ok(&[scan.as_slice(), &["--csv"]].concat()), &arrays, n);
    for (i, row) in rows.iter().enumerate() {
        for (cell, k) in row.iter().zip(&arrays) {
            same(cell, &js[k][i], k);
        }
    }
}

#[test]
fn roll_simulate_poincare_and_sweep_tables_are_their_records() {
    let dir = scratch("csv_columns", "roll");
    let (csv, js) = (dir.join("sim.csv"), dir.join("sim.json"));
    let (c, j) = (csv.to_str().unwrap(), js.to_str().unwrap());
    ok(&[
        "roll",
        "simulate",
        "--periods",
        "2",
        "--csv",
        c,
        "--json",
        j,
    ]);
    let cols = fields_of(&SolutionSample {
        tau: 0.0,
        x: 0.0,
        xdot: 0.0,
    });
    let v = json(&read(&js));
    let n = v["tau"].as_array().unwrap().len();
    assert!(n > 10);
    let rows = shaped(&read(&csv), &cols, n);
    for (i, row) in rows.iter().enumerate() {
        for (cell, k) in row.iter().zip(&cols) {
            same(cell, &v[k][i], k);
        }
    }

    let p = dir.join("poincare.csv");
    let printed = json(&ok(&[
        "roll",
        "poincare",
        "--iterations",
        "5",
        "--csv",
        p.to_str().unwrap(),
    ]));
    let cols = fields_of(&SectionPoint {
        k: 0,
        x: 0.0,
        xdot: 0.0,
    });
    let n = printed["iterations"].as_u64().unwrap() as usize + 1;
    let rows = shaped(&read(&p), &cols, n);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], k.to_string());
    }
    let last = &rows[n - 1];
    same(&last[1], &printed["last_point"][0], "x");
    same(&last[2], &printed["last_point"][1], "xdot");

    for (param, from, to) in [("omega", "0.8", "0.9"), ("forcing", "0.1", "0.2")] {
        let (csv, js) = (dir.join("sweep.csv"), dir.join("sweep.json"));
        ok(&[
            "roll",
            "sweep",
            "--param",
            param,
            "--from",
            from,
            "--to",
            to,
            "--steps",
            "3",
            "--transient",
            "20",
            "--record",
            "4",
            "--csv",
            csv.to_str().unwrap(),
            "--json",
            js.to_str().unwrap(),
        ]);
        let omega = param == "omega";
        let cols = fields_of(&SweepRow {
            omega: omega.then_some(0.0),
            forcing: (!omega).then_some(0.0),
            up: 0,
            escaped: 0,
            period: None,
            amplitude: 0.0,
            x: None,
            xdot: None,
        });
        assert_eq!(cols[0], param);
        let v = json(&read(&js));
        // A row per recorded point, one for a value without any.
        let points = v["points"].as_array().unwrap();
        let expect: Vec<(&Value, Option<&Value>)> = points
            .iter()
            .flat_map(|sp| {
                let rec = sp["points"].as_array().unwrap();
                if rec.is_empty() {
                    vec![(sp, None)]
                } else {
                    rec.iter().map(|y| (sp, Some(y))).collect()
                }
            })
            .collect();
        let rows = shaped(&read(&csv), &cols, expect.len());
        for (row, (sp, y)) in rows.iter().zip(expect) {
            same(&row[0], &sp["value"], "value");
            flag(&row[1], &sp["up"]);
            flag(&row[2], &sp["escaped"]);
            same(&row[3], &sp["period"], "period");
            same(&row[4], &sp["amplitude"], "amplitude");
            same(&row[5], y.map_or(&Value::Null, |y| &y[0]), "x");
            same(&row[6], y.map_or(&Value::Null, |y| &y[1]), "xdot");
        }
    }
}

#[test]
fn basin_and_integrity_tables_are_their_records() {
    let dir = scratch("csv_columns", "basin");
    let (grid, js) = (dir.join("grid.csv"), dir.join("basin.json"));
    ok(&[
        "basin",
        "--nx",
        "6",
        "--nv",
        "5",
        "--cycles",
        "2",
        "--steps",
        "16",
        "--grid-csv",
        grid.to_str().unwrap(),
        "--json",
        js.to_str().unwrap(),
    ]);
    let cols = fields_of(&BasinCell {
        x: 0.0,
        xdot: 0.0,
        class: 0,
        capsize_cycle: 0,
    });
    let v = json(&read(&js));
    let rows = shaped(&read(&grid), &cols, 30);
    let count = |c: &str| rows.iter().filter(|r| r[2] == c).count() as u64;
    assert_eq!(count("0"), v["cells_safe"].as_u64().unwrap());
    assert_eq!(count("1"), v["cells_capsized_positive"].as_u64().unwrap());
    assert_eq!(count("2"), v["cells_capsized_negative"].as_u64().unwrap());
    // Cell centres over the window, row-major from the lowest ẋ.
    let x: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    let v_: Vec<f64> = rows.iter().map(|r| r[1].parse().unwrap()).collect();
    assert_eq!(x[0], x[6]);
    assert!(x[1] > x[0] && v_[6] > v_[0] && v_[0] == v_[5]);
    for r in &rows {
        assert_eq!(r[3] == "0", r[2] == "0", "{r:?}");
    }

    let prefix = dir.join("integ");
    let pre = prefix.to_str().unwrap();
    let o = run(&[
        "integrity",
        "--nx",
        "6",
        "--nv",
        "6",
        "--cycles",
        "2",
        "--forcing",
        "0.05,0.1",
        "--out",
        pre,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&read(&prefix.with_extension("json")));
    let points: Vec<IntegrityPoint> = serde_json::from_value(v["points"].clone()).unwrap();
    let rows: Vec<_> = points.iter().map(IntegrityPoint::row).collect();
    let text = read(&prefix.with_extension("csv"));
    rows_are(&text, &rows);
    assert_eq!(table(&text).0[1], "F");
    assert!(
        points.iter().any(|p| p.attractor.is_none())
            == table(&text).1.iter().any(|r| r[6].is_empty())
    );
}

#[test]
fn melnikov_hb_and_loci_tables_are_their_records() {
    let dir = scratch("csv_columns", "loci");
    let mel = dir.join("mel");
    ok(&["melnikov", "--points", "11", "--out", mel.to_str().unwrap()]);
    let v = json(&read(&mel.with_extension("json")));
    let curve: Vec<MelnikovPoint> = serde_json::from_value(v["curve"].clone()).unwrap();
    let text = read(&mel.with_extension("csv"));
    rows_are(
        &text,
        &curve.iter().map(MelnikovPoint::row).collect::<Vec<_>>(),
    );
    assert_eq!(table(&text).0, ["omega", "F_M", "Ak_min"]);

    let hb = dir.join("hb");
    ok(&["hb", "--out", hb.to_str().unwrap()]);
    let v = json(&read(&hb.with_extension("json")));
    let points: Vec<ResponsePoint> = serde_json::from_value(v["curve"].clone()).unwrap();
    let text = read(&hb.with_extension("csv"));
    rows_are(
        &text,
        &points.iter().map(ResponsePoint::row).collect::<Vec<_>>(),
    );
    for (row, p) in table(&text)
        .1
        .iter()
        .zip(&v["curve"].as_array().unwrap()[..])
    {
        same(&row[1], &p["amplitude"], "max_abs_x");
        flag(&row[4], &p["stable"]);
    }

    let loci = dir.join("loci");
    ok(&[
        "loci",
        "--method",
        "hb",
        "--points",
        "9",
        "--f-max",
        "0.3",
        "--out",
        loci.to_str().unwrap(),
    ]);
    let d: CapsizeDiagram = serde_json::from_str(&read(&loci.with_extension("json"))).unwrap();
    let rows = d.rows(None);
    let text = read(&loci.with_extension("csv"));
    rows_are(&text, &rows);
    assert_eq!(
        table(&text).0,
        [
            "method_id",
            "omega",
            "F_fold",
            "F_instability",
            "F_boundary",
            "Ak_boundary"
        ]
    );
    // The Melnikov curve first, then the wedge, each Ω of the grid.
    let mel = d.melnikov.as_ref().unwrap();
    assert_eq!(rows.len(), mel.curve.len() + d.wedges[0].points.len());
    for (row, p) in table(&text).1.iter().zip(&mel.curve) {
        assert_eq!(row[0], "0");
        assert_eq!(row[4].parse::<f64>().unwrap().to_bits(), p.f.to_bits());
        assert_eq!(row[5].parse::<f64>().unwrap().to_bits(), p.ak.to_bits());
    }
}

const BARGE: &str = r#"name = "Barge"
[hull]
source = "box:L=40,B=10,D=6"
[loading]
volume_m3 = 1200.0
kg_m = 4.0
[roll]
inertia = { kind = "period", t_phi_s = 9.0 }
damping = { kind = "zeta", zeta = 0.05 }
[diagram]
methods = ["hb-3"]
points = 9
f_max = 0.3
"#;

const WIGLEY: &str = r#"name = "small Wigley"
[hull]
source = "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4"
[loading]
volume_m3 = 2776.741017366469
kg_m = 4.9
[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }
[waves]
crests = 8
heel_step_deg = 5.0
[waves.basin]
nx = 11
nv = 9
cycles = 4
"#;

#[test]
fn a_ships_diagram_waves_and_parametric_basin_tables_are_their_records() {
    let dir = scratch("csv_columns", "ship");
    let ship = dir.join("barge.toml");
    std::fs::write(&ship, BARGE).unwrap();
    let out = dir.join("diagram");
    let printed = ok(&[
        "diagram",
        ship.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "-q",
        "--csv",
    ]);
    let text = read(&out.join("diagram.csv"));
    assert_eq!(printed, text);
    let v = json(&read(&out.join("diagram.json")));
    let d: CapsizeDiagram = serde_json::from_value(v["diagram"].clone()).unwrap();
    let waves: DimensionalDiagram = serde_json::from_value(v["waves"].clone()).unwrap();
    let rows = d.rows(Some(&waves.scale));
    rows_are(&text, &rows);
    let header = table(&text).0;
    assert_eq!(
        header[6..],
        [
            "T_w_s",
            "lambda_m",
            "H_m",
            "steepness",
            "realisable",
            "unrealisable_reason"
        ]
    );
    // Each boundary's wave is the scale's, and a row without one is empty.
    for (row, r) in table(&text).1.iter().zip(&rows) {
        match r.f_boundary {
            Some(f) => {
                let w = waves.scale.wave(r.omega, f);
                assert_eq!(row[8].parse::<f64>().unwrap().to_bits(), w.h_m.to_bits());
                assert_eq!(row[10], w.realisable.to_string());
            }
            None => assert!(row[4..].iter().all(String::is_empty), "{row:?}"),
        }
    }

    let ship = dir.join("wigley.toml");
    std::fs::write(&ship, WIGLEY).unwrap();
    let s = ship.to_str().unwrap();
    let out = dir.join("waves");
    ok(&[
        "waves",
        s,
        "--out",
        out.to_str().unwrap(),
        "--speeds",
        "0,10",
        "--headings",
        "180",
        "--heel-step",
        "5",
        "--max-heel",
        "80",
        "--crests",
        "8",
        "--chart-heights",
        "2",
        "--chart-periods",
        "5",
        "--transient-periods",
        "40",
    ]);
    let v = json(&read(&out.join("waves.json")));
    let curves = v["curves"].as_array().unwrap();
    let cols = fields_of(&WaveGzRow {
        heel_deg: 0.0,
        gz_m: curves
            .iter()
            .map(|c| (c["name"].as_str().unwrap().to_string(), None))
            .collect(),
    });
    assert_eq!(cols, ["heel_deg", "gz_calm_m", "gz_crest_m", "gz_trough_m"]);
    let heels = v["heel_deg"].as_array().unwrap();
    let rows = shaped(&read(&out.join("waves.csv")), &cols, heels.len());
    for (j, row) in rows.iter().enumerate() {
        same(&row[0], &heels[j], "heel_deg");
        for (k, c) in curves.iter().enumerate() {
            same(&row[k + 1], &c["gz_m"][j], "gz");
        }
    }
    let passage = &v["passage"];
    let n = passage["crest_m"].as_array().unwrap().len();
    let rows = shaped(
        &read(&out.join("waves_passage.csv")),
        &["crest_m".into(), "gm_m".into()],
        n,
    );
    for (i, row) in rows.iter().enumerate() {
        same(&row[0], &passage["crest_m"][i], "crest_m");
        same(&row[1], &passage["gm_m"][i], "gm_m");
    }
    let cols = fields_of(&AmplitudeRow {
        heading_deg: 0.0,
        speed_kn: 0.0,
        speed_ms: 0.0,
        height_m: 0.0,
        omega_e_rad_s: 0.0,
        amplitude_deg: None,
        capsized: None,
        upright_unstable: None,
        max_modulus: None,
    });
    let mut expect = Vec::new();
    for h in v["headings"].as_array().unwrap() {
        let a = &h["amplitude"];
        let speeds = a["speed_ms"].as_array().unwrap();
        for (i, height) in a["height_m"].as_array().unwrap().iter().enumerate() {
            for (j, u) in speeds.iter().enumerate() {
                expect.push((
                    &h["heading_deg"],
                    u,
                    height,
                    &a["roll"][i * speeds.len() + j],
                ));
            }
        }
    }
    let rows = shaped(&read(&out.join("waves_amplitude.csv")), &cols, expect.len());
    for (row, (beta, u, height, roll)) in rows.iter().zip(expect) {
        same(&row[0], beta, "heading_deg");
        same(&row[2], u, "speed_ms");
        same(&row[3], height, "height_m");
        for (k, name) in [
            (5, "amplitude_deg"),
            (6, "capsized"),
            (7, "upright_unstable"),
            (8, "max_modulus"),
        ] {
            same(&row[k], roll.get(name).unwrap_or(&Value::Null), name);
        }
    }

    let out = dir.join("pbasin");
    ok(&[
        "waves",
        s,
        "--out",
        out.to_str().unwrap(),
        "--basin",
        "--height",
        "5",
        "--speed",
        "4",
        "--wavelength",
        "100",
        "--crest-phase",
        "30",
    ]);
    let v = json(&read(&out.join("param_basin.json")));
    let cols = fields_of(&ParamBasinCell {
        roll_deg: 0.0,
        roll_rate_deg_s: 0.0,
        class: 0,
        capsize_cycle: 0,
        upright: 0,
    });
    let (roll, rate) = (&v["roll_deg"], &v["roll_rate_deg_s"]);
    let nx = roll.as_array().unwrap().len();
    let rows = shaped(&read(&out.join("param_basin.csv")), &cols, 11 * 9);
    for (k, row) in rows.iter().enumerate() {
        same(&row[0], &roll[k % nx], "roll_deg");
        same(&row[1], &rate[k / nx], "roll_rate_deg_s");
        same(&row[2], &v["basin"]["basin"]["classes"][k], "class");
        same(
            &row[3],
            &v["basin"]["basin"]["capsize_cycle"][k],
            "capsize_cycle",
        );
        same(&row[4], &v["basin"]["upright"][k], "upright");
    }
}

#[test]
fn the_seas_table_is_its_record_after_the_comment_lines() {
    let dir = scratch("csv_columns", "seas");
    let out = dir.join("seas");
    let ship = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/wigley.toml");
    ok(&[
        "seas",
        ship,
        "--out",
        out.to_str().unwrap(),
        "--hs",
        "7,8",
        "--tz",
        "9",
        "--realisations",
        "8",
        "--record-periods",
        "150",
        "--methods",
        "brute-force,flux",
    ]);
    let v = json(&read(&out.join("seas.json")));
    let cells: Vec<CellAnswer> = serde_json::from_value(v["cells"].clone()).unwrap();
    let rows: Vec<_> = cells.iter().map(CellAnswer::row).collect();
    let text = read(&out.join("seas.csv"));
    rows_are(&text, &rows);
    let (header, table_rows) = table(&text);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for (row, c) in table_rows.iter().zip(v["cells"].as_array().unwrap()) {
        same(&row[col("hs_m")], &c["hs_m"], "hs_m");
        same(
            &row[col("bf_capsizes")],
            &c["brute_force"]["capsizes"],
            "bf_capsizes",
        );
        same(
            &row[col("flux_probability")],
            &c["flux"]["probability"],
            "flux",
        );
        // Split-time was not asked for: its cells are empty.
        assert_eq!(row[col("st_rate_per_h")], "");
    }
}
