"""Regular-wave theory for a piston wavemaker (the same formulas as include/shoal/physics/wavemaker.hpp).

Dispersion omega^2 = g k tanh(kd); Biesel (1951) H/S0 = 2 sinh^2(kd)/(sinh kd cosh kd + kd); Madsen (1971)
second-order stroke A2 = H^2/(32 d) [3 cosh kd / sinh^3 kd - 2/m1]; Stokes second-order elevation
eta = (H/2) cos(theta) + (k H^2/16) cosh(kd)(2 + cosh 2kd)/sinh^3(kd) cos(2 theta), theta = kx - omega t + phase;
group velocity c_g = (c/2)(1 + 2kd/sinh 2kd).
"""
import math

G = 9.81


def wavenumber(period, depth, g=G):
    omega = 2 * math.pi / period
    k = omega * omega / g
    if k * depth < 1:
        k = omega / math.sqrt(g * depth)
    for _ in range(100):
        t = math.tanh(k * depth)
        f = g * k * t - omega * omega
        df = g * t + g * k * depth * (1 - t * t)
        dk = f / df
        k -= dk
        if abs(dk) < 1e-15 * k:
            break
    return k


class RegularWave:
    def __init__(self, height, period, depth, g=G, phase=0.0, start=0.0):
        self.H, self.T, self.d, self.g, self.phase, self.start = height, period, depth, g, phase, start
        self.omega = 2 * math.pi / period
        self.k = wavenumber(period, depth, g)
        self.L = 2 * math.pi / self.k
        kd = self.k * depth
        self.m1 = 2 * math.sinh(kd) ** 2 / (math.sinh(kd) * math.cosh(kd) + kd)
        self.stroke = height / self.m1
        self.a2 = height ** 2 / (32 * depth) * (3 * math.cosh(kd) / math.sinh(kd) ** 3 - 2 / self.m1)
        self.c = self.L / period
        self.cg = 0.5 * self.c * (1 + 2 * kd / math.sinh(2 * kd))
        self.b2 = self.k * height ** 2 / 16 * math.cosh(kd) * (2 + math.cosh(2 * kd)) / math.sinh(kd) ** 3

    def eta(self, x, t):
        th = self.k * x - self.omega * (t - self.start) - self.phase
        return 0.5 * self.H * math.cos(th) + self.b2 * math.cos(2 * th)
