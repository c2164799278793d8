use super::*;

fn run_all<const L: usize>(
    b: &BatchIntegrator,
    ys: &[[f64; 2]],
    cycles: u32,
) -> Vec<TrajectoryEnd> {
    let mut out = vec![None; ys.len()];
    b.run::<L>(ys.len(), cycles, |k| ys[k], |k, o| out[k] = Some(o));
    out.into_iter()
        .map(|o| o.expect("every trajectory reported"))
        .collect()
}

fn sample_points() -> Vec<[f64; 2]> {
    (0..77)
        .map(|k| {
            let s = k as f64 / 76.0;
            [-0.9 + 2.0 * s, 0.8 * (7.0 * s).sin()]
        })
        .collect()
}

#[test]
fn lane_width_does_not_change_a_bit() {
    let m = Model::escape(0.05, 0.07, 0.85).unwrap();
    let b = BatchIntegrator::new(&m, 40, (-10.0, 1.5), [0.0, 0.0]).unwrap();
    let ys = sample_points();
    let a = run_all::<1>(&b, &ys, 12);
    let c = run_all::<16>(&b, &ys, 12);
    let e = run_all::<5>(&b, &ys, 12);
    assert_eq!(a.len(), c.len());
    for ((p, q), r) in a.iter().zip(&c).zip(&e) {
        assert_eq!(p.class, q.class);
        assert_eq!(p.cycle, q.cycle);
        assert_eq!(p.end[0].to_bits(), q.end[0].to_bits());
        assert_eq!(p.end[1].to_bits(), q.end[1].to_bits());
        assert_eq!(p.end[0].to_bits(), r.end[0].to_bits());
    }
    assert!(a.iter().any(|o| o.class == Class::Safe));
    assert!(a.iter().any(|o| o.class == Class::CapsizedPositive));
}

#[test]
fn batched_agrees_with_the_scalar_fixed_step_rk4() {
    // Same scheme, forcing tabulated vs cos at each stage: the states
    // differ only by rounding of the phase.
    let m = Model::symmetric_cubic(0.05, 0.08, 0.9).unwrap();
    let b = BatchIntegrator::new(&m, 48, (-1.5, 1.5), [0.0, 0.0]).unwrap();
    let ys = sample_points();
    let out = run_all::<16>(&b, &ys, 6);
    let mut compared = 0;
    for (y0, o) in ys.iter().zip(&out) {
        let s = scalar_fixed_step(&m, *y0, 6, 48, (-1.5, 1.5));
        if o.class == Class::Safe && s.class == Class::Safe {
            assert!(
                (o.end[0] - s.end[0]).abs() < 1e-9 && (o.end[1] - s.end[1]).abs() < 1e-9,
                "{y0:?}"
            );
            compared += 1;
        } else {
            assert_eq!(o.class, s.class, "{y0:?}");
            assert_eq!(o.cycle, s.cycle, "{y0:?}");
        }
    }
    assert!(compared > 10);
}

#[test]
fn tabulated_restoring_lanes_match_the_scalar_path() {
    // GZ = GM sin φ tabulated every 5°, two-sided capsize.
    let deg: Vec<f64> = (0..=36).map(|i| 5.0 * i as f64).collect();
    let gz: Vec<f64> = deg.iter().map(|d| 0.8 * d.to_radians().sin()).collect();
    let t = crate::model::TabulatedGz::from_gz(&deg, &gz, 0.8).unwrap();
    let m = Model::new(
        Restoring::Tabulated(t),
        Damping::linear_ratio(0.05),
        0.0,
        crate::model::Forcing {
            f: 0.05,
            omega: 0.9,
            psi0: 0.3,
        },
    )
    .unwrap();
    let b = BatchIntegrator::new(&m, 48, (-1.5, 1.5), [0.0, 0.0]).unwrap();
    let ys: Vec<[f64; 2]> = sample_points()
        .iter()
        .map(|y| [1.2 * y[0], 0.4 * y[1]])
        .collect();
    let out = run_all::<16>(&b, &ys, 6);
    let one = run_all::<1>(&b, &ys, 6);
    let mut sides = [0; 3];
    for ((y0, o), p) in ys.iter().zip(&out).zip(&one) {
        assert_eq!(o.end[0].to_bits(), p.end[0].to_bits());
        let s = scalar_fixed_step(&m, *y0, 6, 48, (-1.5, 1.5));
        assert_eq!(o.class, s.class, "{y0:?}");
        if o.class == Class::Safe {
            assert!((o.end[0] - s.end[0]).abs() < 1e-9 && (o.end[1] - s.end[1]).abs() < 1e-9);
        }
        sides[o.class as usize] += 1;
    }
    assert!(sides.iter().all(|&n| n > 0), "{sides:?}");
}

#[test]
fn table_lanes_equal_the_scalar_curve_bit_for_bit() {
    // Inside, on and beside the nodes, beyond both ends, ±∞ and NaN: the
    // AVX-512 and AVX2 gathers (those the CPU has) and the scalar
    // fallback all give eval's bits.
    let deg: Vec<f64> = (0..=120).map(f64::from).collect();
    let gz: Vec<f64> = deg
        .iter()
        .map(|d| d.to_radians().sin() * (1.0 - d / 90.0))
        .collect();
    let t = crate::model::TabulatedGz::from_gz(&deg, &gz, 1.0).unwrap();
    // Both gather widths the CPU has, and the scalar fallback.
    #[cfg(target_arch = "x86_64")]
    let mut forms = vec![TableLanes {
        table: &t,
        simd: None,
    }];
    #[cfg(not(target_arch = "x86_64"))]
    let forms = vec![TableLanes { table: &t }];
    #[cfg(target_arch = "x86_64")]
    {
        let e = t.even().unwrap();
        if std::arch::is_x86_feature_detected!("avx2") {
            forms.push(TableLanes {
                table: &t,
                simd: Some((e, Gather::Avx2)),
            });
        }
        if std::arch::is_x86_feature_detected!("avx512f") {
            forms.push(TableLanes {
                table: &t,
                simd: Some((e, Gather::Avx512)),
            });
        }
    }
    let mut xs: Vec<f64> = (0..4000).map(|i| -2.5 + 5.0 * i as f64 / 3999.0).collect();
    for k in -120..=120 {
        let node = f64::from(k).to_radians() / t.phi_v;
        xs.extend([node, node.next_down(), node.next_up()]);
    }
    xs.extend([f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1e300, -1e300]);
    while !xs.len().is_multiple_of(16) {
        xs.push(0.5);
    }
    for form in &forms {
        for chunk in xs.chunks_exact(16) {
            let x: [f64; 16] = chunk.try_into().unwrap();
            let got = form.eval(&x);
            for (g, &xi) in got.iter().zip(&x) {
                let want = t.eval(xi);
                assert!(
                    g.to_bits() == want.to_bits() || (g.is_nan() && want.is_nan()),
                    "x={xi}: {g} vs {want}"
                );
            }
        }
    }
}

#[test]
fn rk4_converges_at_fourth_order() {
    // Halving h divides the error (against a fine run) by about 16.
    let m = Model::escape(0.05, 0.05, 0.85).unwrap();
    let y0 = [0.3, 0.1];
    let fine = scalar_fixed_step(&m, y0, 3, 1600, (-10.0, 10.0)).end;
    let e = |n| {
        let y = scalar_fixed_step(&m, y0, 3, n, (-10.0, 10.0)).end;
        ((y[0] - fine[0]).powi(2) + (y[1] - fine[1]).powi(2)).sqrt()
    };
    let ratio = e(25) / e(50);
    assert!(ratio > 12.0 && ratio < 20.0, "ratio {ratio}");
}

#[test]
fn bad_settings_are_errors() {
    let m = Model::escape(0.05, 0.05, 0.85).unwrap();
    assert!(BatchIntegrator::new(&m, 2, (-1.0, 1.0), [0.0, 0.0]).is_err());
    assert!(BatchIntegrator::new(&m, 32, (1.0, -1.0), [0.0, 0.0]).is_err());
    assert!(BatchIntegrator::new(&m, 32, (f64::NAN, 1.0), [0.0, 0.0]).is_err());
}
