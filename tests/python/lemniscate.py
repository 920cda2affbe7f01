"""Turn radius of the target figure-8 on the sphere (a check of scenario paths).

The path is the KiteController's Lemniscate of Booth (docs/REFERENCE_KITE.md,
"Flight controller"; fmu-controller/src/path.rs), with k = (a/b)^2:

    lambda(t) = lambda0 + a sin t / (1 + k cos^2 t)
    phi(t)    = phi0 + k sin t cos t / (1 + k cos^2 t)

drawn on the sphere of radius L (the tether length). The kite's lift must
supply the path's curvature within the sphere's tangent plane: the geodesic
curvature kappa_g = (r' x r'') . n / |r'|^3 (n the outward normal; the
normal curvature 1/L is carried by the tether). kappa_g scales as 1/L, so a
path fixed in angles has turn radii in metres proportional to L.

`rapp_form=True` evaluates the other reading of the paper's Table 1
("a_booth: height", "b_booth: width"), Rapp et al. (2019)'s form:
lambda = b sin t / D, phi = a sin t cos t / D (same D).

Run as a script for the numbers quoted in scenarios/msr-50.toml and
kitesim/README.md: `python tests/python/lemniscate.py`.
"""

import numpy as np


def angles(t, a, b, phi0, lambda0=0.0, rapp_form=False):
    """Azimuth and elevation (rad) of the path at parameter t (rad)."""
    k = (a / b) ** 2
    d = 1.0 + k * np.cos(t) ** 2
    if rapp_form:
        return lambda0 + b * np.sin(t) / d, phi0 + a * np.sin(t) * np.cos(t) / d
    return lambda0 + a * np.sin(t) / d, phi0 + k * np.sin(t) * np.cos(t) / d


def points(t, a, b, phi0, radius=1.0, rapp_form=False):
    lam, phi = angles(t, a, b, phi0, rapp_form=rapp_form)
    return radius * np.stack(
        [np.cos(lam) * np.cos(phi), np.sin(lam) * np.cos(phi), np.sin(phi)], axis=-1
    )


def geodesic_turn_radius(r):
    """1/|kappa_g| (m) at each point of a closed curve on a sphere centred at
    the origin, sampled at n equally spaced parameter values (rows of r).

    Derivatives by central differences on the periodic parameter (error
    O((2 pi / n)^2)); kappa_g does not depend on the parametrisation."""
    h = 2.0 * np.pi / len(r)
    d1 = (np.roll(r, -1, axis=0) - np.roll(r, 1, axis=0)) / (2.0 * h)
    d2 = (np.roll(r, -1, axis=0) - 2.0 * r + np.roll(r, 1, axis=0)) / h**2
    nrm = r / np.linalg.norm(r, axis=1, keepdims=True)
    kg = np.einsum("ij,ij->i", np.cross(d1, d2), nrm) / np.linalg.norm(d1, axis=1) ** 3
    with np.errstate(divide="ignore"):
        return 1.0 / np.abs(kg)


def turn_radius(a, b, phi0, radius, n=20000, rapp_form=False):
    """The path's turn radius (m) at n points of one lap. Returns (t, R)."""
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    return t, geodesic_turn_radius(points(t, a, b, phi0, radius, rapp_form))


def min_turn_radius(a, b, phi0, radius, rapp_form=False):
    """Smallest turn radius of the path (m): at the lobe ends."""
    return float(np.min(turn_radius(a, b, phi0, radius, rapp_form=rapp_form)[1]))


def extent(a, b, phi0, rapp_form=False):
    """Half-width in azimuth and half-height in elevation (rad)."""
    lam, phi = angles(np.linspace(0, 2 * np.pi, 20001), a, b, phi0, rapp_form=rapp_form)
    return float(np.max(np.abs(lam))), float(0.5 * (np.max(phi) - np.min(phi)))


def flat_lobe_end_radius(a, b):
    """Small-angle limit of the lobe-end turn radius on the unit sphere:
    at t = pi/2, lambda'' = -a (1 + 2k) and |phi'| = k, so R = k^2 / (a (1 + 2k))."""
    k = (a / b) ** 2
    return k * k / (a * (1.0 + 2.0 * k))


def b_for_radius(a, phi0, radius, target, lo=0.3, hi=10.0):
    """The b (a held) whose lobe-end radius at `radius` is `target` (m):
    bisection, R falls monotonically as b grows (flatter lobes)."""
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if min_turn_radius(a, mid, phi0, radius, rapp_form=False) > target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


if __name__ == "__main__":
    for L in (50.0, 125.0, 200.0):
        print(f"paper path a=0.8 b=1.6 at L={L:5.0f} m: R_min = {min_turn_radius(0.8, 1.6, 0.3, L):6.3f} m")
    print("extent (half-width, half-height) rad:", extent(0.8, 1.6, 0.3))
    r125 = min_turn_radius(0.8, 1.6, 0.3, 125.0)
    b = b_for_radius(0.8, 0.3, 50.0, r125)
    print(f"a=0.8 with the 125 m radius at 50 m: b = {b:.4f}, extent {extent(0.8, b, 0.3)}")
    print("a=0.5 b=0.845 at 50 m: R_min", min_turn_radius(0.5, 0.845, 0.3, 50.0),
          "extent", extent(0.5, 0.845, 0.3))
    print("Rapp reading (lambda = b sin t / D, phi = a sin t cos t / D):",
          "extent", extent(0.8, 1.6, 0.3, rapp_form=True),
          "R_min at 50 m", min_turn_radius(0.8, 1.6, 0.3, 50.0, rapp_form=True))
