#!/usr/bin/env python3
"""The closed-form stress of a homogeneous uniaxial path, against a material-point summary.json.

Usage: finite_strain_closed_form.py SUMMARY LAW MODE E NU [YIELD HARDENING] [TOLERANCE]
LAW: neo-hookean, hencky or j2; MODE: uniaxial_strain or uniaxial_stress. F = diag(l, s, s),
Cauchy sigma = tau / J, J = l s^2; Lame lam = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
  neo-Hookean (Bonet & Wood 2008, 6.4.3): tau = mu (b - I) + lam ln J I; in uniaxial stress s
    solves mu (s^2 - 1) + lam ln(l s^2) = 0 (bisection here).
  Hencky: tau = lam tr(ln V) I + 2 mu ln V; uniaxial stress: s = l^-nu, tau_xx = E ln l.
  j2 (logarithmic strains, linear hardening), uniaxial stress: |tau| = (sy + H |ln l|) / (1 + H / E)
    once plastic, else E |ln l|; J = exp((1 - 2 nu) tau / E); eps_p = |ln l| - |tau| / E.
Prints the largest relative error and exits 1 when it exceeds TOLERANCE (default 1e-9).
"""
import json
import math
import sys


def bisect(f, lo, hi):
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (f(lo) > 0) == (f(mid) > 0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def expected(law, mode, l, E, nu, sy, H):
    """(sigma_xx, sigma_yy, lateral stretch, plastic strain or None)."""
    lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
    if law == "neo-hookean":
        if mode == "uniaxial_strain":
            s = 1.0
        else:
            s = bisect(lambda s: mu * (s * s - 1) + lam * math.log(l * s * s), 0.2, 5.0)
        J = l * s * s
        return (mu * (l * l - 1) + lam * math.log(J)) / J, (mu * (s * s - 1) + lam * math.log(J)) / J, s, None
    if law == "hencky":
        if mode == "uniaxial_strain":
            return (lam + 2 * mu) * math.log(l) / l, lam * math.log(l) / l, 1.0, None
        s = l ** -nu
        return E * math.log(l) / (l * s * s), 0.0, s, None
    if law == "j2" and mode == "uniaxial_stress":
        strain = abs(math.log(l))
        tau = E * strain if E * strain <= sy else (sy + H * strain) / (1 + H / E)
        tau = math.copysign(tau, math.log(l))
        J = math.exp((1 - 2 * nu) * tau / E)
        return tau / J, 0.0, math.sqrt(J / l), strain - abs(tau) / E
    sys.exit(f"no closed form for {law} in {mode}")


def main():
    args = sys.argv[1:]
    path, law, mode, E, nu = args[0], args[1], args[2], float(args[3]), float(args[4])
    sy, H = (float(args[5]), float(args[6])) if law == "j2" else (0.0, 0.0)
    rest = args[7:] if law == "j2" else args[5:]
    tolerance = float(rest[0]) if rest else 1e-9
    s = json.load(open(path))
    if s.get("status") != "ok" or not s.get("path"):
        sys.exit(f"the run did not complete: {s.get('status')} {s.get('error', '')}")
    worst = 0.0
    for p in s["path"]:
        sxx, syy, lateral, ep = expected(law, mode, p["stretch"], E, nu, sy, H)
        scale = abs(sxx)
        errors = [abs(p["cauchy_xx"] - sxx) / scale, abs(p["cauchy_yy"] - syy) / scale,
                  abs(p["cauchy_zz"] - syy) / scale, abs(p["stretches"][1] - lateral), abs(p["stretches"][2] - lateral)]
        if ep is not None:
            errors.append(abs(p["history"]["plastic_strain"] - ep))
        worst = max(worst, max(errors))
    verdict = "within" if worst <= tolerance else "EXCEEDS"
    print(f"{law} {mode}: {len(s['path'])} states, closed-form max relative error {worst:.3e} {verdict} {tolerance:g}")
    sys.exit(0 if worst <= tolerance else 1)


main()
