"""The path's turn radius on the sphere (lemniscate.py), quoted in
scenarios/msr-50.toml, adcp-50.toml and kitesim/README.md ("Table 2")."""
import numpy as np
import pytest

from lemniscate import (b_for_radius, extent, flat_lobe_end_radius, geodesic_turn_radius, min_turn_radius,
                        turn_radius)


@pytest.mark.parametrize("rho", [0.05, 0.3, 1.0])
def test_small_circle_has_the_exact_geodesic_radius(rho):
    # A circle of angular radius rho on the sphere of radius L turns with
    # geodesic radius L tan(rho) (a great circle, rho = pi/2, does not turn).
    L = 50.0
    t = np.linspace(0.0, 2.0 * np.pi, 4000, endpoint=False)
    e = np.array([np.cos(0.3), 0.0, np.sin(0.3)])
    e1 = np.array([-np.sin(0.3), 0.0, np.cos(0.3)])
    e2 = np.cross(e, e1)
    r = L * (np.cos(rho) * e + np.sin(rho) * (np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2)))
    np.testing.assert_allclose(geodesic_turn_radius(r), L * np.tan(rho), rtol=1e-5)


def test_lobe_ends_are_the_tightest_turns_and_match_the_flat_limit():
    # Small path (azimuth +-0.05, elevation +-0.005 rad: the height is set by
    # k = (a/b)^2 alone): the sphere is flat there, and the lobe-end radius
    # is k^2 / (a (1 + 2k)) (lambda'' = -a (1 + 2k), |phi'| = k).
    a, b, L = 0.05, 0.5, 1000.0
    t, r = turn_radius(a, b, 0.0, L)
    assert abs(t[np.argmin(r)] % np.pi - np.pi / 2) < 1e-3
    np.testing.assert_allclose(r.min(), L * flat_lobe_end_radius(a, b), rtol=1e-3)


def test_paper_path_radius_scales_with_the_tether_length():
    r50, r125, r200 = (min_turn_radius(0.8, 1.6, 0.3, L) for L in (50.0, 125.0, 200.0))
    assert r50 == pytest.approx(2.72, abs=0.01)
    assert r125 == pytest.approx(6.81, abs=0.01)
    np.testing.assert_allclose([r125 / r50, r200 / r50], [2.5, 4.0], rtol=1e-6)
    half_width, half_height = extent(0.8, 1.6, 0.3)
    assert half_width == pytest.approx(0.8) and half_height == pytest.approx(0.1118, abs=1e-4)


def test_rapp_reading_of_table_1_sweeps_past_the_cross_flow_plane():
    # a = height, b = width in Rapp et al.'s form: azimuth +-1.6 rad, beyond
    # +-pi/2, where the kite would fly against the flow.
    half_width, _ = extent(0.8, 1.6, 0.3, rapp_form=True)
    assert half_width > np.pi / 2


def test_b_giving_the_125m_radius_at_50m():
    # The lobe-radius criterion with a = 0.8 held: b = 1.20, a taller path
    # (half-height 0.185 rad against 0.112), as quoted in kitesim/README.md.
    target = min_turn_radius(0.8, 1.6, 0.3, 125.0)
    b = b_for_radius(0.8, 0.3, 50.0, target)
    assert b == pytest.approx(1.1994, abs=1e-3)
    assert min_turn_radius(0.8, b, 0.3, 50.0) == pytest.approx(target, rel=1e-6)
    assert extent(0.8, b, 0.3)[1] == pytest.approx(0.185, abs=1e-3)
