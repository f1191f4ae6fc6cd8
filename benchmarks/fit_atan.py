"""Prints the constants of `crates/rotkit/src/lanes/atan2.rs` (the core's atan2).

P: a Chebyshev fit (mpmath.chebyfit, near-minimax) of (atan √u − √u) / u^{3/2} on
[0, tan²(π/8)], 12 coefficients, ascending powers of u, with the largest error it
contributes to atan t (in units of 2⁻⁵³ of t) once the coefficients are rounded to
doubles. K and atan c: rounded to a multiple of 2⁻⁴⁰ plus the remainder, so that the
high parts of K ± atan c add exactly.
"""
import mpmath as mp

mp.mp.dps = 50
T8 = mp.tan(mp.pi / 8)


def p_exact(u):
    if u == 0:
        return mp.mpf(-1) / 3
    s = mp.sqrt(u)
    return (mp.atan(s) - s) / (u * s)


def main():
    coef = [float(c) for c in mp.chebyfit(p_exact, [0, T8 * T8], 12)[::-1]]
    worst = max(
        abs(sum(mp.mpf(c) * u**k for k, c in enumerate(coef)) - p_exact(u)) * u
        for u in (T8 * T8 * i / 2000 for i in range(2001))
    )
    print("const P: [f64; 12] = [")
    for c in coef:
        print(f"    {c!r},")
    print("];")
    print(f"// fit error on atan t: {float(worst / mp.mpf(2) ** -53):.3f} × 2⁻⁵³ t")
    print(f"const TAN_PI_8: f64 = {float(T8)!r};  // below tan(π/8): {mp.mpf(float(T8)) < T8}")
    q = mp.mpf(2) ** 40
    for name, v in [("FRAC_PI_4", mp.pi / 4), ("FRAC_PI_2", mp.pi / 2), ("PI", mp.pi)]:
        hi = mp.nint(v * q) / q
        print(f"const {name}: (f64, f64) = ({float(hi)!r}, {float(v - hi)!r});")


if __name__ == "__main__":
    main()
