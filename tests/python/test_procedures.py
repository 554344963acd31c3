"""Test procedures (toolkit `procedures`, built-in programs nhtsaJTurn, pulse, randomSteer)
against the quantities of their defining documents."""
import math
import subprocess
import sys

import numpy as np
import pytest

from chassis_toolkit import ChassisFMU, simulate
from chassis_toolkit.procedures import (REFERENCE_SPEED, braking_in_turn, constant_radius, fmvss126,
                                        fmvss126_amplitudes, iso7401, response_times, slowly_increasing_steer,
                                        split_mu)
from chassis_toolkit.handling import transfer_function
from chassis_toolkit.simulate import vehicle_values

G = 9.80665


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return ChassisFMU(fmu_path)


def linear_car(fmu, speed):
    # Linear tyres of different stiffness per load front and rear (an understeering car), no
    # drag, lift or rolling resistance: the bicycle model of Allen eqs 9-10 holds exactly in
    # steady state (see test_toolkit's gradient test).
    linear = fmu.item("tyre.front.law", "linear")
    return {"vehicle.preset": fmu.item("vehicle.preset", "passengerCar"), "vehicle.initialSpeed": speed,
            "tyre.front.law": linear, "tyre.rear.law": linear,
            "tyre.front.linear.corneringStiffness": 50000.0, "tyre.rear.linear.corneringStiffness": 70000.0,
            "aero.Cd": 0.0, "aero.ClFront": 0.0, "aero.ClRear": 0.0,
            "tyre.front.rollingResistance": 0.0, "tyre.rear.rollingResistance": 0.0}


def bicycle(fmu, base):
    """Wheelbase, steering ratio and the FMU's understeer gradient (Allen eqs 9-10, rad/(m/s2))."""
    v = fmu.values(base, ["vehicle.wheelbase", "steer.ratio", "vehicle.understeerGradient"])
    return v["vehicle.wheelbase"], v["steer.ratio"], v["vehicle.understeerGradient"]


def bicycle_model(fmu, base, u):
    """The linear 2-DOF bicycle model (lateral velocity, yaw rate; input the steering-wheel
    angle) of the vehicle: an independent implementation on its mass, yaw inertia, CG position
    and rear axle cornering stiffness, the front one lowered so that the model's understeer
    gradient is the FMU's (which includes the steer compliance). Returns (A, B, i_s, L, K)."""
    v = fmu.values({**base, "vehicle.initialSpeed": u},
                   ["vehicle.mass", "vehicle.IzzTotal", "vehicle.cgToFront", "vehicle.wheelbase",
                    "steer.ratio", "vehicle.understeerGradient", "axle.rear.corneringStiffness"])
    m, iz, a, L, ratio, K, cr = v.values()
    b = L - a
    cf = b / (K * L / m + a / cr)  # K = m / L (b / C_f - a / C_r)
    A = np.array([[-(cf + cr) / (m * u), -(a * cf - b * cr) / (m * u) - u],
                  [-(a * cf - b * cr) / (iz * u), -(a * a * cf + b * b * cr) / (iz * u)]])
    B = np.array([[cf / m / ratio], [a * cf / iz / ratio]])
    return A, B, ratio, L, K


def bicycle_ramp_a(fmu, base, u, rate_deg_s=13.5):
    """A (deg) of the bicycle model under the slowly increasing steer and its regression, and
    the steady-state angle L / R + K a_y at 0.3 g."""
    from scipy import signal
    A, B, ratio, L, K = bicycle_model(fmu, base, u)
    C = np.array([[A[0, 0], A[0, 1] + u]])  # a_y = dv/dt + u r
    t = np.arange(0.0, 11.0, 1e-3)
    delta = np.radians(rate_deg_s) * t
    _, ay, _ = signal.lsim((A, B, C, np.array([[B[0, 0]]])), delta, t)
    sel = (ay >= 0.1 * G) & (ay <= 0.375 * G)
    c1, c0 = np.polyfit(np.degrees(delta[sel]), ay[sel], 1)
    return (0.3 * G - c0) / c1, math.degrees(ratio * (L / u ** 2 + K) * 0.3 * G)


def test_j266_reference_angle_is_the_bicycle_models_at_0_3_g_and_50_mph(fmu):
    base = linear_car(fmu, 30.0)  # the procedure drives at 50 mph whatever the base speed
    s = slowly_increasing_steer(fmu, base)
    assert s.speed_kmh == pytest.approx(REFERENCE_SPEED * 3.6) == pytest.approx(80.467, abs=1e-3)
    ramp, steady = bicycle_ramp_a(fmu, base, REFERENCE_SPEED)
    assert s.a_left_deg == -s.a_right_deg
    assert s.a_deg == pytest.approx(ramp, rel=0.015), (s.a_deg, ramp)
    # At 13.5 deg/s the response lags the steering: A lies above the steady-state angle
    # L / R + K a_y (Allen eqs 9-10), by the ramp rate times the lag (0.1-0.2 s).
    assert 0.1 < (s.a_deg - steady) / 13.5 < 0.2
    # FMVSS 126 S7.6: A to 0.1 deg.
    assert round(s.a_deg, 1) == s.a_deg


def test_fishhook_and_nhtsa_j_turn_amplitudes_are_fixed_at_50_mph(fmu):
    a = slowly_increasing_steer(fmu, vehicle_values(fmu, "smallSuv")).a_deg
    for mph in (35.0, 50.0):
        _, s = simulate("smallSuv", "fishhook", mph * 0.44704, fmu=fmu, stop_time=1.5)
        assert s.case["steering_for_0.3g_deg"] == a
        assert s.amplitude_deg == pytest.approx(6.5 * a, abs=1e-9)
    res, s = simulate("smallSuv", "nhtsa-j-turn", 35 * 0.44704, fmu=fmu)
    assert s.amplitude_deg == pytest.approx(8.0 * a, abs=1e-9)
    # The FMU's program: 1000 deg/s up to 8 A, held 3 s, back to zero; coasting.
    t = np.asarray(res["time"])
    d = np.degrees(np.asarray(res["steer.appliedSteeringWheelAngle"]))
    t_up = 8.0 * a / 1000.0
    assert np.interp(1.0 + t_up / 2, t, d) == pytest.approx(4.0 * a, rel=0.02)
    assert np.interp(1.0 + t_up + 2.9, t, d) == pytest.approx(8.0 * a, abs=1e-9)
    assert np.interp(1.0 + 2 * t_up + 3.05, t, d) == 0.0
    assert s.program_end_s == pytest.approx(1.0 + 2 * t_up + 3.0 + 1.0)


def test_fmvss126_series_amplitudes_follow_s7_9():
    # 1.5 A, up by 0.5 A, to the larger of 6.5 A and 270 deg; 300 deg where 6.5 A exceeds it.
    assert fmvss126_amplitudes(20.0) == [30.0 + 10.0 * k for k in range(24)] + [270.0]
    assert fmvss126_amplitudes(44.0) == [66.0 + 22.0 * k for k in range(10)] + [286.0]
    assert fmvss126_amplitudes(48.0) == [72.0 + 24.0 * k for k in range(10)] + [300.0]
    assert fmvss126_amplitudes(50.0) == [75.0 + 25.0 * k for k in range(10)]
    assert fmvss126_amplitudes(41.6)[-1] == 270.4


def test_fmvss126_series_judges_every_amplitude_with_the_single_run_verdict(fmu):
    series = fmvss126(fmu, "passengerCar", 80 / 3.6, directions=("left",))
    a = series.a_deg
    assert [r.amplitude_deg for r in series.runs] == fmvss126_amplitudes(a)
    # This car spins without ESC: the first failing run and the series verdict.
    first = next(r for r in series.runs if r.verdict.startswith("FAIL"))
    assert series.verdict.startswith("FAIL (") and f"{first.amplitude_deg:.1f} deg" in series.verdict
    for r in (series.runs[0], first, series.runs[-1]):
        _, s = simulate("passengerCar", "sine-with-dwell", 80 / 3.6, math.radians(r.amplitude_deg), fmu=fmu)
        assert s.swd_verdict == r.verdict
        assert s.swd[0].value == r.yaw_ratio_1000 and s.swd[2].value == r.lateral_displacement_m
    # More rear grip: every run of the series passes.
    grip = {"road.rl.frictionScale": 1.2, "road.rr.frictionScale": 1.2}
    assert fmvss126(fmu, "passengerCar", 80 / 3.6, grip, directions=("right",)).verdict == "PASS"


def test_pulse_and_random_steer_give_the_bicycle_models_yaw_gain(fmu):
    # Steady-state yaw-rate gain of the bicycle model, r / delta_sw = u / (L + K u^2) / ratio.
    u = 80 / 3.6
    base = linear_car(fmu, u)
    L, ratio, K = bicycle(fmu, base)
    gain = u / (L + K * u * u) / ratio
    rec = ["steer.appliedSteeringWheelAngle", "body.yawRate"]
    res, _ = simulate(None, "pulse", u, math.radians(20.0), base, fmu=fmu, record=rec, output_interval=0.005)
    f, h_pulse, _, _ = transfer_function(res["time"], res[rec[0]], res[rec[1]], (0.05, 3.0))
    assert np.interp(0.1, f, h_pulse) == pytest.approx(gain, rel=0.03)
    res, _ = simulate(None, "random-steer", u, math.radians(5.0), {**base, "manoeuvre.sweepDuration": 60.0},
                      fmu=fmu, record=rec, output_interval=0.01)
    f2, h_rand, _, coh = transfer_function(res["time"], res[rec[0]], res[rec[1]], (0.1, 2.0), segment=10.0)
    assert np.min(coh) > 0.95
    assert h_rand[0] == pytest.approx(gain, rel=0.05)
    # Two excitations, one transfer function: pulse and random steer agree over the band.
    assert np.max(np.abs(np.interp(f2, f, h_pulse) / h_rand - 1.0)) < 0.05


def test_braking_in_turn_starts_on_its_circle_and_decelerates_as_the_brakes_say(fmu):
    b = braking_in_turn(fmu, "passengerCar", radius=100.0, ay=5.0, decelerations=(0.0, 2.0))
    assert b.radius_reached_m == pytest.approx(100.0, rel=1e-3)
    assert b.speed_kmh == pytest.approx(math.sqrt(500.0) * 3.6)
    coast, brake = b.runs
    # Newton: the brake torques add their force / mass to the coasting deceleration.
    assert brake.mean_deceleration - coast.mean_deceleration == pytest.approx(2.0, rel=0.02)
    # Coasting keeps close to the circle; braking at 2 m/s2 turns this car in (yaw rate above v/R).
    assert coast.yaw_rate_ratio == pytest.approx(1.0, abs=0.06) and abs(coast.path_deviation_m) < 0.1
    assert brake.yaw_rate_ratio > coast.yaw_rate_ratio and not brake.locked_wheels


def test_split_mu_yaws_towards_the_high_friction_side(fmu):
    # ISO 8855: the brake forces on the high side outweigh the low side's, M_z = -sum(y F_x) > 0
    # with the high side on the left (y > 0), and the car yaws left, towards it.
    left = split_mu(fmu, "passengerCar", high_side="left")
    right = split_mu(fmu, "passengerCar", high_side="right")
    assert left.yaw_moment_nm > 100.0 and left.peak_yaw_rate_deg_s > 1.0
    assert left.yaw_angle_1s_deg > 0 and left.lateral_displacement_2s_m > 0
    for k in ("yaw_moment_nm", "peak_yaw_rate_deg_s", "yaw_angle_2s_deg", "lateral_displacement_2s_m"):
        assert getattr(right, k) == pytest.approx(-getattr(left, k), rel=1e-6, abs=1e-9), k
    # The same friction on both sides: no yaw moment, no yaw.
    even = split_mu(fmu, "passengerCar", friction_low=1.0)
    assert abs(even.yaw_moment_nm) < 1.0 and abs(even.peak_yaw_rate_deg_s) < 0.01
    # Newton: the brake torques add their force / mass to the coasting deceleration (drag, rolling resistance).
    coast = split_mu(fmu, "passengerCar", friction_low=1.0, deceleration=0.0)
    assert even.mean_deceleration - coast.mean_deceleration == pytest.approx(3.0, rel=0.02)


def test_procedure_command_prints_and_refuses_options_of_other_procedures(tmp_path):
    def cli(*args):
        return subprocess.run([sys.executable, "-m", "chassis_toolkit.cli", "procedure", *args, "--out", str(tmp_path)],
                              capture_output=True, text=True)
    r = cli("j266", "--vehicle", "smallSuv")
    assert r.returncode == 0, r.stderr
    assert "A                    23.1 deg at the steering wheel" in r.stdout
    assert (tmp_path / "procedure_j266_smallSuv.json").exists()
    r = cli("j266", "--radius", "40")
    assert r.returncode == 2 and "chassis: error: --radius is not an option of procedure j266" in r.stderr
    r = cli("split-mu", "--param", "road.fl.frictionScale=0.5")
    assert r.returncode == 2 and "road.fl.frictionScale: set by the procedure itself" in r.stderr


def test_iso_4138_constant_radius_gives_the_bicycle_models_gradients(fmu):
    base = linear_car(fmu, 20.0)
    base.pop("vehicle.initialSpeed")  # the procedure's speed steps
    c = constant_radius(fmu, None, radius=100.0, ays=(1.0, 2.0, 3.0, 4.0), params=base, driver="toolkit")
    assert [round(p.ay, 1) for p in c.points] == [1.0, 2.0, 3.0, 4.0] and c.not_steady is None
    assert all(p.radius_m == pytest.approx(100.0, rel=1e-3) for p in c.points)
    # On a constant radius delta = L / R + K a_y: the slope is the understeer gradient (Allen
    # eq 9), which the FMU computes from the axle cornering stiffnesses and steer compliance.
    v = fmu.values({**base, "vehicle.initialSpeed": 20.0}, ["vehicle.understeerGradient", "vehicle.rollGradient"])
    assert c.understeer_gradient_deg_g == pytest.approx(math.degrees(v["vehicle.understeerGradient"]) * G, rel=0.05)
    assert c.roll_gradient_deg_g == pytest.approx(math.degrees(v["vehicle.rollGradient"]) * G, rel=0.05)
    # The intercept is the kinematic angle i_s L / R.
    L, ratio, _ = bicycle(fmu, {**base, "vehicle.initialSpeed": 20.0})
    x = np.array([p.ay for p in c.points])
    y = np.array([p.steering_wheel_angle_deg for p in c.points])
    assert np.polyfit(x, y, 1)[1] == pytest.approx(math.degrees(ratio * L / 100.0), rel=0.03)
    # Past the limit the controller cannot hold the circle, and the procedure says so.
    c = constant_radius(fmu, "smallSuv", ays=(2.0, 4.0, 9.0), driver="toolkit")
    assert len(c.points) == 2 and c.not_steady.startswith("a_y 9 m/s2")


def test_iso_4138_with_the_driver_fmu_gives_the_same_understeer_gradient(fmu):
    # The Driver FMU follows the circle and holds the speed through the wheel torques: the
    # same vehicle gives the understeer gradient of the FMU's Allen eqs 9-10 and of the
    # toolkit's curvature controller.
    base = linear_car(fmu, 20.0)
    base.pop("vehicle.initialSpeed")
    d = constant_radius(fmu, None, radius=100.0, ays=(1.0, 2.5, 4.0), params=base)
    assert d.driver == "fmu" and len(d.points) == 3 and d.not_steady is None
    assert all(abs(p.cross_track_error_m) < 0.5 and p.radius_m == pytest.approx(100.0, rel=0.01) for p in d.points)
    k = fmu.values({**base, "vehicle.initialSpeed": 20.0}, ["vehicle.understeerGradient"])["vehicle.understeerGradient"]
    assert d.understeer_gradient_deg_g == pytest.approx(math.degrees(k) * G, rel=0.05)
    t = constant_radius(fmu, None, radius=100.0, ays=(1.0, 2.5, 4.0), params=base, driver="toolkit")
    assert d.understeer_gradient_deg_g == pytest.approx(t.understeer_gradient_deg_g, rel=0.03)


def test_the_new_programs_run_from_the_fmus_parameters_alone(fmu_path, variables):
    # Any importer: start values only, names and items from the model description.
    from fmpy import simulate_fmu

    def kind(item):
        return next(int(i.value) for i in variables["manoeuvre.kind"].declaredType.items if i.name == item)
    out = ["steer.appliedSteeringWheelAngle", "wheel.rl.appliedDriveTorque", "manoeuvre.endTime"]
    common = {"vehicle.initialSpeed": 20.0, "manoeuvre.startTime": 0.5}
    res = simulate_fmu(fmu_path, stop_time=6.0, output_interval=0.001, output=out, start_values={
        **common, "manoeuvre.kind": kind("nhtsaJTurn"), "manoeuvre.amplitude": 2.0, "manoeuvre.rate": 17.453,
        "manoeuvre.holdTime": 2.0})
    d, t = res[out[0]], res["time"]
    assert np.interp(0.5 + 1.0 / 17.453, t, d) == pytest.approx(1.0, rel=1e-3)
    assert d[np.searchsorted(t, 2.0)] == 2.0 and d[-1] == 0.0
    assert res[out[2]][0] == pytest.approx(0.5 + 2 * 2.0 / 17.453 + 2.0 + 1.0)
    assert np.all(res[out[1]][t > 0.5 + 1e-9] == 0.0)  # coasting from the start of steer
    res = simulate_fmu(fmu_path, stop_time=2.0, output_interval=0.001, output=out, start_values={
        **common, "manoeuvre.kind": kind("pulse"), "manoeuvre.amplitude": 0.3, "manoeuvre.pulseDuration": 0.5})
    d, t = res[out[0]], res["time"]
    assert d[np.searchsorted(t, 0.75 - 1e-9)] == pytest.approx(0.3) and np.max(d) == pytest.approx(0.3)
    assert np.trapezoid(d, t) == pytest.approx(0.3 * 0.5 / 2, rel=1e-3)
    assert np.any(res[out[1]][t > 1.0] > 0.0)  # speed held
    start = {**common, "manoeuvre.kind": kind("randomSteer"), "manoeuvre.amplitude": 0.05,
             "manoeuvre.sweepDuration": 20.0, "manoeuvre.seed": 3}
    a = simulate_fmu(fmu_path, stop_time=21.0, output_interval=0.01, output=out, start_values=start)
    b = simulate_fmu(fmu_path, stop_time=21.0, output_interval=0.01, output=out,
                     start_values={**start, "manoeuvre.seed": 4})
    mid = (a["time"] > 2.0) & (a["time"] < 19.0)
    assert np.sqrt(np.mean(a[out[0]][mid] ** 2)) == pytest.approx(0.05, rel=0.1)
    assert not np.allclose(a[out[0]], b[out[0]])


def test_iso_7401_step_and_frequency_response_are_the_bicycle_models(fmu):
    from scipy import signal
    u = 80 / 3.6
    base = linear_car(fmu, u)
    base.pop("vehicle.initialSpeed")
    r = iso7401(fmu, None, u, base)
    assert r.steady_ay == pytest.approx(4.0, rel=0.01)
    A, B, ratio, L, K = bicycle_model(fmu, base, u)
    yaw = signal.StateSpace(A, B, np.array([[0.0, 1.0]]), np.array([[0.0]]))
    assert r.yaw_rate_gain == pytest.approx(u / (L + K * u * u) / ratio, rel=0.02)
    # The same step through the bicycle model: response time (50 % steer to 90 % yaw rate).
    t = np.arange(0.0, 5.0, 1e-3)
    amp = math.radians(r.step_amplitude_deg)
    rate = math.radians(500.0)
    _, y, _ = signal.lsim(yaw, np.minimum(rate * t, amp), t)
    _, t90, _, _ = response_times(t, y, 0.5 * amp / rate)
    assert r.yaw_response_time_s == pytest.approx(t90, rel=0.15)
    # Frequency response up to 1 Hz, where roll and tyre lag still add little: gain and phase.
    for f in (0.2, 0.5, 1.0):
        hb = np.linalg.solve(2j * np.pi * f * np.eye(2) - A, B)[1, 0]  # yaw rate over steering
        for mag, phase in (r.pulse[f], r.random[f]):
            assert mag == pytest.approx(abs(hb), rel=0.04), f
            assert phase == pytest.approx(math.degrees(np.angle(hb)), abs=3.0), f
    assert r.random_coherence_min > 0.95
