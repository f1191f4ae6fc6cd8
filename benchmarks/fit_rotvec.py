"""Prints the series constants of `rotkit::lanes::half_angle_sincos` (the rotation-vector series).

With h = θ/2 and u = h² ≤ π²/4 (θ ≤ π):

    sin(h)/h = 1 − u/6 + u² P(u),      cos h = 1 − u/2 + u² Q(u).

P and Q are Chebyshev fits (mpmath.chebyfit, near-minimax) of the tails, degree 6 and 7,
ascending powers of u. Printed with each: the largest error the fit with its
coefficients rounded to doubles contributes to sin(h)/h or cos h (absolute), sampled
at 4001 points of [0, π²/4]. The fits themselves are within 3e-18 (P, degree 6) and 1e-19
(Q, degree 7; at degree 6 it would be 6e-17); rounded to doubles, 6e-18 and 1.5e-17
(0.03 and 0.07 of the float64 epsilon), the latter mostly the rounding of 1/24 times u².
"""
import mpmath as mp

mp.mp.dps = 50
U = mp.pi**2 / 4


def series(u, first):
    """Σ_{k≥2} (−1)^k u^(k−2) / (2k + first)!, for small u (the tails' limit at 0)."""
    return sum(mp.mpf(-1) ** k * u ** (k - 2) / mp.factorial(2 * k + first) for k in range(2, 40))


def sinc_tail(u):
    if u < mp.mpf("1e-8"):
        return series(u, 1)
    h = mp.sqrt(u)
    return (mp.sin(h) / h - 1 + u / 6) / u**2


def cos_tail(u):
    if u < mp.mpf("1e-8"):
        return series(u, 0)
    h = mp.sqrt(u)
    return (mp.cos(h) - 1 + u / 2) / u**2


def fit(name, f, degree=7):
    coef = [float(c) for c in mp.chebyfit(f, [0, U], degree + 1)[::-1]]
    worst = max(
        abs(sum(mp.mpf(c) * u**k for k, c in enumerate(coef)) - f(u)) * u**2
        for u in (U * i / 4000 for i in range(4001))
    )
    print(f"const {name}: [f64; {len(coef)}] = [")
    for c in coef:
        print(f"    {c!r},")
    print(f"]; // largest error contributed: {mp.nstr(worst, 3)}")


def main():
    fit("SINC_TAIL", sinc_tail, 6)
    fit("COS_TAIL", cos_tail)
    sixth = mp.mpf(1) / 6
    hi = float(sixth)
    print(f"const SIXTH: (f64, f64) = ({hi!r}, {float(sixth - hi)!r});")
    print(f"const PI2_4: f64 = {float(U)!r};")


if __name__ == "__main__":
    main()
