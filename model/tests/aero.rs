//! The exact quasi-steady force of paper eq. (20)–(21) against the static force (docs/model.md §3.1)
//! and the linearised Appendix B coefficients (docs/model.md §4).

use gallop_model::aero::{coefficients, exact_force, static_force};
use gallop_model::section::{Curve, SectionCurves};
use gallop_model::{AeroCoefficients, Air, Cable, Section};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The sample cable of docs/model.md §1 (only `D` matters here).
fn cable() -> Cable {
    Cable::sample(1.8, 6.18)
}

/// A polynomial section with every power up to 4 in both curves (no symmetry to hide behind).
fn polynomial_section() -> Section {
    Section {
        name: "test polynomial".into(),
        theta0: 0.0,
        curves: SectionCurves::Analytic {
            drag: Curve::Polynomial(vec![0.9, 0.3, -0.5, 0.2, 0.05]),
            lift: Curve::Polynomial(vec![0.2, -1.1, 0.4, 0.8, -0.1]),
        },
    }
}

/// Central difference of `f` at 0 with step `h`, Richardson-extrapolated: error O(h⁴).
fn derivative_at_zero(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    (4.0 * d(h) - d(2.0 * h)) / 3.0
}

/// The six coefficients by differentiating the exact force at zero perturbation.
fn differentiated(
    section: &Section,
    air: &Air,
    cable: &Cable,
    u: f64,
    phi: f64,
) -> AeroCoefficients {
    let force = |theta: f64, vdot: f64, wdot: f64| {
        exact_force(section, air, cable, u, phi, theta, vdot, wdot).unwrap()
    };
    let (h_theta, h_speed) = (1e-3, 1e-3 * u);
    let d_theta = |i: usize| derivative_at_zero(|t| component(force(t, 0.0, 0.0), i), h_theta);
    let d_vdot = |i: usize| derivative_at_zero(|v| component(force(0.0, v, 0.0), i), h_speed);
    let d_wdot = |i: usize| derivative_at_zero(|w| component(force(0.0, 0.0, w), i), h_speed);
    AeroCoefficients {
        c2th: d_theta(0),
        c2v: d_vdot(0),
        c2w: d_wdot(0),
        c3th: d_theta(1),
        c3v: d_vdot(1),
        c3w: d_wdot(1),
    }
}

/// Component `i` (0: along abar2, 1: along abar3) of a force pair.
fn component(force: (f64, f64), i: usize) -> f64 {
    if i == 0 { force.0 } else { force.1 }
}

/// Largest relative difference, each coefficient against the largest of its own unit group
/// (`c*th` in N/m per rad; `c*v`, `c*w` in N s/m²).
fn relative_difference(a: &AeroCoefficients, b: &AeroCoefficients) -> f64 {
    let twist = [(a.c2th, b.c2th), (a.c3th, b.c3th)];
    let speed = [
        (a.c2v, b.c2v),
        (a.c2w, b.c2w),
        (a.c3v, b.c3v),
        (a.c3w, b.c3w),
    ];
    let group = |pairs: &[(f64, f64)]| {
        let scale = pairs.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
        pairs
            .iter()
            .fold(0.0f64, |m, p| m.max((p.0 - p.1).abs() / scale))
    };
    group(&twist).max(group(&speed))
}

/// Protects Appendix B (docs/model.md §4): at 120 seeded random states per section (CS1-like, CS2-like,
/// a quartic polynomial; phi in (−60°, 60°), U in (1, 40) m/s, theta0 in (−90°, 90°)), central
/// differences of the exact force (20) equal `aero::coefficients` to 1e-8 of the largest
/// coefficient of the same unit.
#[test]
fn appendix_b_coefficients_are_the_derivatives_of_the_exact_force() {
    let air = Air::default();
    let cable = cable();
    let mut rng = ChaCha8Rng::seed_from_u64(0xae20);
    let mut worst: f64 = 0.0;
    for base in [
        Section::cs1_like(),
        Section::cs2_like(),
        polynomial_section(),
    ] {
        for _ in 0..120 {
            let phi = rng.random_range(-60.0f64..60.0).to_radians();
            let u = rng.random_range(1.0..40.0);
            let section = Section {
                theta0: rng.random_range(-90.0f64..90.0).to_radians(),
                ..base.clone()
            };
            let expected = coefficients(&section, &air, &cable, u, phi).unwrap();
            let measured = differentiated(&section, &air, &cable, u, phi);
            let relative = relative_difference(&measured, &expected);
            worst = worst.max(relative);
            assert!(
                relative < 1e-8,
                "{} at phi = {:.2}°, U = {u:.2}, theta0 = {:.2}°: {relative:e}\n{measured:?}\n{expected:?}",
                section.name,
                phi.to_degrees(),
                section.theta0.to_degrees()
            );
        }
    }
    println!("Appendix B vs differentiated exact force: worst relative difference {worst:.3e}");
}

/// Protects the orientation a1 = a_x (docs/model.md §2–3): with no perturbation the exact force is the
/// static force bbar2 = ½ rho U² D (−c_l cos phi + c_d sin phi), bbar3 likewise.
#[test]
fn unperturbed_exact_force_is_the_static_force() {
    let air = Air::default();
    let cable = cable();
    let mut rng = ChaCha8Rng::seed_from_u64(0x57a7);
    for base in [
        Section::cs1_like(),
        Section::cs2_like(),
        polynomial_section(),
    ] {
        for _ in 0..100 {
            let phi = rng.random_range(-60.0f64..60.0).to_radians();
            let u = rng.random_range(1.0..40.0);
            let section = Section {
                theta0: rng.random_range(-90.0f64..90.0).to_radians(),
                ..base.clone()
            };
            let (b2, b3) = exact_force(&section, &air, &cable, u, phi, 0.0, 0.0, 0.0).unwrap();
            let (s2, s3) = static_force(&section, &air, &cable, u, phi).unwrap();
            let scale = s2.abs().max(s3.abs());
            assert!(
                (b2 - s2).abs() <= 1e-14 * scale && (b3 - s3).abs() <= 1e-14 * scale,
                "{}: exact ({b2}, {b3}) vs static ({s2}, {s3})",
                section.name
            );
        }
    }
}

/// Protects docs/model.md §4's phi = 0 checks: c2v = −½ rho U D (c_d + c_l') (Den Hartog) and
/// c3w = −rho U D c_d, from both the Appendix B formulas and the differentiated exact force.
#[test]
fn den_hartog_identities_at_zero_swing() {
    let air = Air::default();
    let cable = cable();
    for base in [
        Section::cs1_like(),
        Section::cs2_like(),
        polynomial_section(),
    ] {
        for theta0_deg in [-80.0f64, -44.4, -1.0, 0.0, 10.0, 60.0] {
            let section = Section {
                theta0: theta0_deg.to_radians(),
                ..base.clone()
            };
            let v = section.at_gamma(0.0).unwrap();
            for u in [2.0, 6.2, 25.0] {
                let rud = air.density * u * cable.diameter;
                let den_hartog = -0.5 * rud * (v.cd + v.cl_prime);
                let drag_damping = -rud * v.cd;
                let scale = rud * (v.cd.abs() + v.cl_prime.abs());
                let formulas = coefficients(&section, &air, &cable, u, 0.0).unwrap();
                let exact = differentiated(&section, &air, &cable, u, 0.0);
                for c in [formulas, exact] {
                    assert!(
                        (c.c2v - den_hartog).abs() < 1e-9 * scale,
                        "c2v {} vs {den_hartog}",
                        c.c2v
                    );
                    assert!(
                        (c.c3w - drag_damping).abs() < 1e-9 * scale,
                        "c3w {} vs {drag_damping}",
                        c.c3w
                    );
                }
            }
        }
    }
}

/// Protects the twist sign of docs/model.md §1: at rest (no velocities) a twist theta lowers the angle
/// of attack, gamma = −phi − theta, so the force at (phi, theta) equals the static force's
/// section values at gamma = −phi − theta.
#[test]
fn twist_lowers_the_angle_of_attack() {
    let air = Air::default();
    let cable = cable();
    let section = polynomial_section();
    let (phi, theta, u) = (0.3f64, 0.2f64, 12.0);
    let (b2, b3) = exact_force(&section, &air, &cable, u, phi, theta, 0.0, 0.0).unwrap();
    let v = section.at_gamma(-phi - theta).unwrap();
    let q = 0.5 * air.density * u * u * cable.diameter;
    let (s, c) = phi.sin_cos();
    let (e2, e3) = (q * (-v.cl * c + v.cd * s), q * (v.cd * c + v.cl * s));
    assert!((b2 - e2).abs() < 1e-13 * q && (b3 - e3).abs() < 1e-13 * q);
}
