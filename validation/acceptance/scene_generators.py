"""Discs a case builds by rule rather than lists (the spec's `discs = {generator = ..., ...}`), the same
discs as the dem2d-validate case builds in C++: random draws from MT19937 seeded as GSL's gsl_rng_set does
(Matsumoto & Nishimura's init_genrand), uniform = the 32-bit output / 2^32 (gsl_rng_uniform)."""
import math


class MT19937:
    """The Mersenne Twister, 32-bit outputs (Matsumoto & Nishimura 1998; GSL's gsl_rng_mt19937)."""

    def __init__(self, seed):
        seed = seed or 4357  # GSL: seed 0 means 4357
        self.mt = [seed & 0xFFFFFFFF]
        for i in range(1, 624):
            self.mt.append((1812433253 * (self.mt[-1] ^ (self.mt[-1] >> 30)) + i) & 0xFFFFFFFF)
        self.index = 624

    def next_u32(self):
        if self.index >= 624:
            mt = self.mt
            for i in range(624):
                y = (mt[i] & 0x80000000) | (mt[(i + 1) % 624] & 0x7FFFFFFF)
                mt[i] = mt[(i + 397) % 624] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        y ^= y >> 18
        return y

    def uniform(self):
        return self.next_u32() / 4294967296.0


def periodic_box(seed, nx, ny, width_m, height_m, radius_m):
    """validation/analytic/periodic_seam.cpp (c): an nx x ny grid of discs of radii r (0.8 + 0.4 U), random
    velocities in [-0.5, 0.5) m/s and spins in [-500, 500) rad/s, drawn in that order per disc."""
    rng = MT19937(seed)
    discs = []
    for i in range(nx):
        for j in range(ny):
            d = {"radius_m": radius_m * (0.8 + 0.4 * rng.uniform()), "x_m": (i + 0.5) * width_m / nx, "y_m": (j + 0.5) * height_m / ny}
            d["vx_m_s"] = rng.uniform() - 0.5
            d["vy_m_s"] = rng.uniform() - 0.5
            d["omega_rad_s"] = 1e3 * (rng.uniform() - 0.5)
            discs.append(d)
    return discs


def seam_pair(centre_m, width_m, radius_m, speed_m_s, y_m):
    """validation/analytic/periodic_seam.cpp (b): two discs at centre -/+ 1.05 r approaching at -/+ speed."""
    a = {"x_m": math.fmod(centre_m - 1.05 * radius_m + width_m, width_m), "y_m": y_m, "radius_m": radius_m, "vx_m_s": speed_m_s}
    b = {"x_m": math.fmod(centre_m + 1.05 * radius_m + width_m, width_m), "y_m": y_m, "radius_m": radius_m, "vx_m_s": -speed_m_s}
    return [a, b]


GENERATORS = {"periodic_box": periodic_box, "seam_pair": seam_pair}


def generate(spec, scene):
    """The discs of a `{generator = NAME, ...}` spec; width_m defaults to the scene's periodic width."""
    args = {k: v for k, v in spec.items() if k != "generator"}
    if "width_m" not in args and "domain" in scene:
        args["width_m"] = scene["domain"]["periodic_width_m"]
    return GENERATORS[spec["generator"]](**args)


def incline(scene, theta_deg, mu, g=9.81):
    """validation/analytic/incline_and_drag.cpp: the wall tilted by theta (normal (-sin, cos)), friction mu on
    the discs and the wall, the disc at rest on it at the static overlap m g cos(theta) / kn."""
    th = theta_deg * math.pi / 180.0
    scene["material"]["friction"] = mu
    w = scene["wall"][0]
    w["normal"] = [-math.sin(th), math.cos(th)]
    d = scene["disc"][0]
    r = d["radius_m"]
    m = scene["material"]["density_kg_m3"] * math.pi * r * r * scene["material"]["thickness_m"]
    delta_static = m * g * math.cos(th) / scene["material"]["kn_N_m"]
    d["x_m"] = (r - delta_static) * w["normal"][0]
    d["y_m"] = (r - delta_static) * w["normal"][1]
    return scene


def pressed_on_wall(scene, g, zeta, amplitude_fraction=0.5):
    """validation/analytic/convergence_and_stability.cpp: a disc pressed on the floor by the body force g,
    released from rest at the static overlap d_s = m g / kn plus an amplitude A = d_s / 2."""
    scene.setdefault("domain", {})["gravity_m_s2"] = [0.0, -g]
    scene["material"]["damping_ratio"] = zeta
    d = scene["disc"][0]
    r = d["radius_m"]
    m = scene["material"]["density_kg_m3"] * math.pi * r * r * scene["material"]["thickness_m"]
    ds = m * g / scene["material"]["kn_N_m"]
    d["x_m"], d["y_m"], d["vy_m_s"] = 0.0, r - (ds + amplitude_fraction * ds), 0.0
    return scene


TRANSFORMS = {"incline": incline, "pressed_on_wall": pressed_on_wall}


def transform(spec, scene):
    args = {k: v for k, v in spec.items() if k != "name"}
    return TRANSFORMS[spec["name"]](scene, **args)
