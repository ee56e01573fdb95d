#!/usr/bin/env python3
"""Independent second reading of Dandoloff & Grahovski, "An Exactly Solvable Case
for a Thin Elastic Rod" (seed 000_f2d0ca436bdb563b).

Everything is rederived from the model itself:
  * Frenet-Serret frame (t, n, b) of a space curve; for constant (k0, tau0) an
    explicit circular helix in ambient R^3 coordinates is used as well;
  * the material frame exactly as printed in eq:localbas, and the frame with d1, d2
    exchanged (the one the paper actually uses);
  * the twist vector from k = 1/2 sum_i d_i x d_i'  (so that d_i' = k x d_i);
  * torque law M = k1 d1 + a k2 d2 + b k3 d3;
  * balance laws F' = 0, M' + d3 x F = 0 in ambient coordinates, projected on d_i.

For every entry we decide
  LOCAL : does the printed equation follow from the printed predecessors by the
          operation the paper names?
  GLOBAL: is it true for the model (chain from first principles)?
with verdict words holds / convention / typo / fails, plus a dimensional check
(s, lengths ~ L;  k0, tau0, phi_s ~ 1/L;  F_i, C0 ~ 1/L^2;  a, b, m dimensionless).

Run:  python3 crosscheck.py            (prints the markdown table, < 1 min)
      python3 crosscheck.py > crosscheck.md
"""
import sys
import platform
import sympy as sp
import mpmath as mp

mp.mp.dps = 30

ROWS = []          # (label, local, global, dim, note)
EVID = []          # evidence lines (printed after the table)


def row(label, local, glob, dim, note=""):
    ROWS.append((label, local, glob, dim, note))


def ev(label, text):
    EVID.append((label, text))


def is_zero(e):
    e = sp.simplify(sp.expand_trig(sp.expand(e)))
    return e == 0


# ----------------------------------------------------------------------------
# symbols
# ----------------------------------------------------------------------------
s = sp.Symbol('s', real=True)
a, b = sp.symbols('a b', positive=True)
k0, tau0 = sp.symbols('k0 tau0', positive=True)
C0 = sp.Symbol('C0', real=True)             # constant of eq:phi_s  (b phi_s^2 = ... + C0)
m = sp.Symbol('m', positive=True)           # MODULUS of sn, 0<m<1
mp_ = sp.sqrt(1 - m**2)                     # complementary modulus m'
phi = sp.Function('phi')(s)
kap = sp.Function('kappa')(s)
tau = sp.Function('tau')(s)
F1, F2, F3 = [sp.Function('F%d' % i)(s) for i in (1, 2, 3)]
p, pp, ppp, ph = sp.symbols('p pp ppp ph', real=True)   # phi_s, phi_ss, phi_sss, phi (plain)

def plain(e):
    """replace phi(s) and its derivatives by plain symbols ph, p, pp, ppp"""
    return e.subs({phi.diff(s, 3): ppp, phi.diff(s, 2): pp, phi.diff(s): p}).subs(phi, ph)

# ----------------------------------------------------------------------------
# dimensional analysis
# ----------------------------------------------------------------------------
Ldim = sp.Symbol('L', positive=True)
F1s, F2s, F3s = sp.symbols('F1s F2s F3s', real=True)
Fa, Fb, Fc = sp.symbols('F_1 F_2 F_3', real=True)
kk1, kk2, kk3, kk1s, kk2s, kk3s = sp.symbols('k_1 k_2 k_3 k_1s k_2s k_3s', real=True)
uu, us, uss = sp.symbols('u u_s u_ss', real=True)
Asym, Bsym, Csym, ll, dd, s0 = sp.symbols('A B C l d s0', real=True)
Kc, Ec = sp.symbols('K E', positive=True)
DIMS = {s: 1, k0: -1, tau0: -1, p: -1, pp: -2, ppp: -3, C0: -2,
        Fa: -2, Fb: -2, Fc: -2, F1s: -3, F2s: -3, F3s: -3,
        kk1: -1, kk2: -1, kk3: -1, kk1s: -2, kk2s: -2, kk3s: -2,
        us: -1, uss: -2, Asym: -4, Bsym: -4, Csym: -4, ll: 1, dd: 1, s0: 1}


def dim_exps(expr):
    """set of L-exponents of the additive terms of expr, or None if a
    transcendental function receives a dimensional argument"""
    e = expr.subs({x: x * Ldim**d for x, d in DIMS.items()}, simultaneous=True)
    e = sp.expand(sp.powsimp(sp.expand_power_base(e, force=True), force=True))
    for f in e.atoms(sp.Function, sp.Pow):
        if isinstance(f, sp.Pow):
            if f.exp.has(Ldim):
                return None
            continue
        if any(arg.has(Ldim) for arg in f.args):
            fa = [sp.simplify(arg) for arg in f.args]
            if any(x.has(Ldim) for x in fa):
                return None
    ex = set()
    for t in sp.Add.make_args(e):
        _, dep = t.as_independent(Ldim)
        if dep == 1:
            ex.add(sp.Integer(0))
        else:
            base, xp = sp.powsimp(dep, force=True).as_base_exp()
            ex.add(xp if base == Ldim else sp.nan)
    return ex


def dimflag(*sides):
    """sides: expressions that must all carry one and the same dimension"""
    ex = set()
    for sd in sides:
        r = dim_exps(sd)
        if r is None:
            return 'INHOMOG (dimensional argument)'
        ex |= r
    if len(ex) == 1:
        (e,) = ex
        return 'ok [L^%s]' % e
    return 'INHOMOG %s' % sorted(ex, key=lambda x: float(x) if sp.sympify(x).is_number else 0)


# ----------------------------------------------------------------------------
# 1. Frenet-Serret frame and material frame, abstract (components on t,n,b)
#    The Frenet basis is right-handed (t x n = b), so the ordinary cross
#    product formula is valid on (t,n,b) components; v' = dv/ds + w_F x v with
#    the Frenet Darboux vector w_F = tau t + kappa b.
# ----------------------------------------------------------------------------
T, N, B = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
wF = tau * T + kap * B


def Dv(v):
    return v.diff(s) + wF.cross(v)


# eq:fren-ser : t' = kappa n, n' = -kappa t + tau b, b' = -tau n
fs_ok = (Dv(T) - kap * N == sp.zeros(3, 1) and Dv(N) - (-kap * T + tau * B) == sp.zeros(3, 1)
         and Dv(B) - (-tau * N) == sp.zeros(3, 1))

# explicit circular helix in ambient coordinates (constant k0, tau0):
# k0 = w sin(al), tau0 = w cos(al), w = sqrt(k0^2 + tau0^2)
wh, al = sp.symbols('w alpha', positive=True)
R = sp.Matrix([sp.sin(al) / wh * sp.cos(wh * s), sp.sin(al) / wh * sp.sin(wh * s), sp.cos(al) * s])
t_a = R.diff(s)
n_a = -sp.Matrix([sp.cos(wh * s), sp.sin(wh * s), 0])
b_a = t_a.cross(n_a)
K0h, T0h = wh * sp.sin(al), wh * sp.cos(al)


def tsimp(e):
    """fast exact zero-normal form: trig atoms -> symbols, reduce modulo sin^2+cos^2-1"""
    e = sp.expand(e)
    rep, rels = {}, []
    derivs = sorted(e.atoms(sp.Derivative), key=lambda x: -sp.count_ops(x))
    for i, dv in enumerate(derivs):
        rep[dv] = sp.Symbol('_D%d' % i)
    e = e.subs(rep)
    funcs = [f for f in e.atoms(sp.Function) if not isinstance(f, (sp.sin, sp.cos))]
    e = e.subs({f: sp.Symbol('_U%d' % i) for i, f in enumerate(funcs)})
    e = sp.expand(sp.expand_trig(e))
    args = {f.args[0] for f in e.atoms(sp.sin, sp.cos)}
    for i, x in enumerate(args):
        S_, C_ = sp.Symbol('_S%d' % i), sp.Symbol('_C%d' % i)
        e = e.subs({sp.sin(x): S_, sp.cos(x): C_})
        rels.append(S_**2 + C_**2 - 1)
    num = sp.numer(sp.together(e))
    num = sp.expand(num)
    if num == 0:
        return 0
    if not rels:
        return num
    gens = sorted(num.free_symbols | set().union(*[r.free_symbols for r in rels]), key=str)
    _, rem = sp.reduced(num, rels, *gens)
    return sp.expand(rem)


helix_ok = (tsimp(t_a.dot(t_a) - 1) == 0 and tsimp(n_a.dot(n_a) - 1) == 0
            and tsimp(t_a.dot(n_a)) == 0
            and all(tsimp(x) == 0 for x in (t_a.diff(s) - K0h * n_a))
            and all(tsimp(x) == 0 for x in (n_a.diff(s) - (-K0h * t_a + T0h * b_a)))
            and all(tsimp(x) == 0 for x in (b_a.diff(s) + T0h * n_a)))
ev('eq:fren-ser', 'abstract Darboux form reproduces (1): %s; explicit helix R=(r cos ws, r sin ws, c s) '
   'has |t|=1, kappa=k0, tau=tau0 and satisfies all three FS equations: %s' % (fs_ok, helix_ok))
row('eq:fren-ser', 'holds', 'holds', dimflag(kk1, k0, tau0),
    'standard; note the text calls the components t_i, n_i, b_i')


def frames(tt, nn, bb, ph_):
    """printed frame (eq:localbas) and the d1<->d2 exchanged frame"""
    d1 = -nn * sp.sin(ph_) + bb * sp.cos(ph_)
    d2 = nn * sp.cos(ph_) + bb * sp.sin(ph_)
    printed = (d1, d2, tt)
    swapped = (d2, d1, tt)
    return printed, swapped


PR, SW = frames(T, N, B, phi)
orient_pr = sp.simplify(PR[0].cross(PR[1]).dot(PR[2]))
orient_sw = sp.simplify(SW[0].cross(SW[1]).dot(SW[2]))
ev('eq:localbas', '(d1 x d2).d3 = %s for the printed frame (LEFT-handed); = %s after d1<->d2 '
   '(right-handed). Also the text lists (d1,d2,d2).' % (orient_pr, orient_sw))


def twist(frame, D=Dv):
    k = sp.zeros(3, 1)
    for d in frame:
        k += d.cross(D(d))
    k = k / 2
    # check d_i' = k x d_i
    ok = all(sp.simplify(D(d) - k.cross(d)) == sp.zeros(3, 1) for d in frame)
    comps = [sp.simplify(k.dot(d)) for d in frame]
    return k, comps, ok


k_pr, kc_pr, okpr = twist(PR)
k_sw, kc_sw, oksw = twist(SW)
paper_k = [kap * sp.sin(phi), kap * sp.cos(phi), tau + phi.diff(s)]
ev('eq:kappa_0', 'k = 1/2 sum d_i x d_i\' ; d_i\'=k x d_i verified: printed %s, swapped %s. '
   'components on printed frame: %s ; on swapped frame: %s' % (okpr, oksw, kc_pr, kc_sw))
kappa0_printed = all(sp.simplify(x - y) == 0 for x, y in zip(kc_pr, paper_k))
kappa0_swapped = all(sp.simplify(x - y) == 0 for x, y in zip(kc_sw, paper_k))

# same thing in ambient coordinates on the explicit helix
PRa, SWa = frames(t_a, n_a, b_a, phi)


def twist_amb(frame):
    k = sp.zeros(3, 1)
    for d in frame:
        k += d.cross(d.diff(s))
    k = k / 2
    return [k.dot(d) for d in frame]


kca_pr = twist_amb(PRa)
kca_sw = twist_amb(SWa)
amb_k_pr = all(tsimp(x - y) == 0 for x, y in
               zip(kca_pr, [K0h * sp.cos(phi), K0h * sp.sin(phi), T0h + phi.diff(s)]))
amb_k_sw = all(tsimp(x - y) == 0 for x, y in
               zip(kca_sw, [K0h * sp.sin(phi), K0h * sp.cos(phi), T0h + phi.diff(s)]))
ev('eq:kappa_0', 'explicit ambient helix (k0 = w sin(alpha), tau0 = w cos(alpha)): printed frame gives '
   '(k0 cos phi, k0 sin phi, tau0+phi_s): %s ; swapped frame gives (k0 sin phi, k0 cos phi, '
   'tau0+phi_s): %s' % (amb_k_pr, amb_k_sw))

row('eq:localbas', 'holds (definition)', 'convention',
    'ok [L^0] (unit vectors)',
    'printed frame is LEFT-handed: d1 x d2 = -d3. Everything after it uses the right-handed frame '
    'd1 = n cos(phi) + b sin(phi), d2 = -n sin(phi) + b cos(phi), d3 = t (d1<->d2 exchanged). '
    'Equivalently the printed model = paper model with phi -> phi + pi/2.')
row('eq:kappa_0', 'convention' if not kappa0_printed else 'holds',
    'convention' if kappa0_swapped else 'fails', dimflag(kk1, k0 * sp.sin(ph), tau0 + p),
    'from the printed frame: k = (kappa cos(phi), kappa sin(phi), tau + phi_s); the printed '
    '(kappa sin, kappa cos, tau+phi_s) holds for the d1<->d2 exchanged (right-handed) frame')

# ----------------------------------------------------------------------------
# 2. torque, energy, balance laws; six scalar equations
# ----------------------------------------------------------------------------
def six_equations(frame, kc, D):
    """project F'=0 and M' + d3 x F = 0 on the frame; F = sum F_i d_i"""
    d1, d2, d3 = frame
    Fv = F1 * d1 + F2 * d2 + F3 * d3
    Mv = kc[0] * d1 + a * kc[1] * d2 + b * kc[2] * d3
    e1 = D(Fv)
    e2 = D(Mv) + d3.cross(Fv)
    return [sp.simplify(e1.dot(d)) for d in frame] + [sp.simplify(e2.dot(d)) for d in frame], Mv


K1, K2, K3 = kc_sw
printed_six = [
    F1.diff(s) + K2 * F3 - K3 * F2,
    F2.diff(s) + K3 * F1 - K1 * F3,
    F3.diff(s) + K1 * F2 - K2 * F1,
    F1 - (-a * K2.diff(s) + (b - 1) * K1 * K3),
    F2 - (K1.diff(s) + (b - a) * K2 * K3),
    b * K3.diff(s) + (a - 1) * K1 * K2]
six_sw, M_sw = six_equations(SW, kc_sw, Dv)
six_pr, M_pr = six_equations(PR, kc_pr, Dv)


def same_eq(e, f):
    """e == 0 equivalent to f == 0 (equal up to a nonzero constant factor)"""
    if sp.simplify(e - f) == 0:
        return True
    q = sp.simplify(e / f)
    return q.is_number and q != 0


# projections: F' gives rows 0-2, moment gives rows 3-5 ; the moment rows d1,d2
# contain F2, F1 respectively and d3 gives eq f3
sw_match = [same_eq(six_sw[0], printed_six[0]), same_eq(six_sw[1], printed_six[1]),
            same_eq(six_sw[2], printed_six[2]), same_eq(six_sw[4], printed_six[3]),
            same_eq(six_sw[3], printed_six[4]), same_eq(six_sw[5], printed_six[5])]
# printed frame with its own (correct) components; compare with printed forms with
# k -> -k (the components of the axial vector k flip sign in a left-handed basis)
kpr = kc_pr
neg = [-x for x in kpr]
printed_six_neg = [
    F1.diff(s) + neg[1] * F3 - neg[2] * F2,
    F2.diff(s) + neg[2] * F1 - neg[0] * F3,
    F3.diff(s) + neg[0] * F2 - neg[1] * F1,
    F1 - (-a * neg[1].diff(s) + (b - 1) * neg[0] * neg[2]),
    F2 - (neg[0].diff(s) + (b - a) * neg[1] * neg[2]),
    b * neg[2].diff(s) + (a - 1) * neg[0] * neg[1]]
pr_match_neg = [same_eq(six_pr[0], printed_six_neg[0]), same_eq(six_pr[1], printed_six_neg[1]),
                same_eq(six_pr[2], printed_six_neg[2]), same_eq(six_pr[4], printed_six_neg[3]),
                same_eq(six_pr[3], printed_six_neg[4]), same_eq(six_pr[5], printed_six_neg[5])]
pr_match_lit = [same_eq(six_pr[i], printed_six[i].subs({}))
                for i in range(3)]  # naive: printed formulas with printed-frame k comps
ev('f1s..f3', 'swapped (right-handed) frame reproduces the six printed equations: %s' % sw_match)
ev('f1s..f3', 'printed (left-handed) frame with its own k-components reproduces them only with '
   'k -> -k (axial vector in a left-handed basis): %s' % pr_match_neg)

# same on the explicit ambient helix (constant k0, tau0), swapped frame
Ka = [K0h * sp.sin(phi), K0h * sp.cos(phi), T0h + phi.diff(s)]
Fv_a = F1 * SWa[0] + F2 * SWa[1] + F3 * SWa[2]
Mv_a = Ka[0] * SWa[0] + a * Ka[1] * SWa[1] + b * Ka[2] * SWa[2]
eF = Fv_a.diff(s)
eM = Mv_a.diff(s) + SWa[2].cross(Fv_a)
pr6c = [e.subs({kap: K0h, tau: T0h}).doit() for e in printed_six]
amb_match = [tsimp(eF.dot(SWa[0]) - pr6c[0]) == 0, tsimp(eF.dot(SWa[1]) - pr6c[1]) == 0,
             tsimp(eF.dot(SWa[2]) - pr6c[2]) == 0, tsimp(eM.dot(SWa[1]) - pr6c[3]) == 0,
             tsimp(eM.dot(SWa[0]) + pr6c[4]) == 0, tsimp(eM.dot(SWa[2]) - pr6c[5]) == 0]
ev('f1s..f3', 'ambient helix, F and M expanded on the swapped frame, F\'=0 and M\'+d3xF=0 '
   'differentiated in R^3 and projected: six printed equations reproduced %s' % amb_match)

# energy
Hdens = sp.simplify(M_sw.dot(k_sw))
row('eq:torque', 'holds (constitutive)', 'holds', dimflag(kk1, a * kk2, b * kk3), '')
helast_ok = sp.simplify(Hdens - (K1**2 + a * K2**2 + b * K3**2)) == 0
row('eq:Helast', 'holds' if helast_ok else 'fails', 'holds', dimflag(ll * kk1**2, ll * a * kk2**2) + ' (energy / bending stiffness)',
    'M.k = k1^2 + a k2^2 + b k3^2 for any orthonormal frame; cosmetic: s is both the upper limit '
    'and the integration variable')
row('eq:Kirchhoff-m', 'holds (balance laws)', 'holds', dimflag(kk1s, Fa), 'M_s ~ k_s, F ~ 1/L^2')

names6 = ['eq:Krichhoff-helix-f1s', 'eq:Krichhoff-helix-f2s', 'eq:Krichhoff-helix-f3s',
          'eq:Krichhoff-helix-f1', 'eq:Krichhoff-helix-f2', 'eq:Krichhoff-helix-f3']
dims6 = [dimflag(F1s + kk2 * Fc - kk3 * Fb), dimflag(F2s + kk3 * Fa - kk1 * Fc),
         dimflag(F3s + kk1 * Fb - kk2 * Fa), dimflag(Fa, -a * kk2s + (b - 1) * kk1 * kk3),
         dimflag(Fb, kk1s + (b - a) * kk2 * kk3), dimflag(b * kk3s + (a - 1) * kk1 * kk2)]
for i, nm in enumerate(names6):
    row(nm, 'convention' if (sw_match[i] and not False) else 'fails',
        'convention' if sw_match[i] else 'fails', dims6[i],
        'exact in the right-handed d1<->d2 frame; in the printed left-handed frame the same '
        'formulas hold with k -> -k' if pr_match_neg[i] else 'printed frame gives a different form')

# literal printed frame with the printed formulas and its own components: fails
lit = [same_eq(six_pr[0], printed_six[0].subs({})), ]
K1p, K2p, K3p = kc_pr
printed_six_lit = [
    F1.diff(s) + K2p * F3 - K3p * F2, F2.diff(s) + K3p * F1 - K1p * F3,
    F3.diff(s) + K1p * F2 - K2p * F1, F1 - (-a * K2p.diff(s) + (b - 1) * K1p * K3p),
    F2 - (K1p.diff(s) + (b - a) * K2p * K3p), b * K3p.diff(s) + (a - 1) * K1p * K2p]
lit_match = [same_eq(six_pr[0], printed_six_lit[0]), same_eq(six_pr[1], printed_six_lit[1]),
             same_eq(six_pr[2], printed_six_lit[2]), same_eq(six_pr[4], printed_six_lit[3]),
             same_eq(six_pr[3], printed_six_lit[4]), same_eq(six_pr[5], printed_six_lit[5])]
ev('f1s..f3', 'printed frame + printed formulas with the printed-frame components (k cos, k sin, '
   'tau+phi_s) reproduce the projections: %s' % lit_match)
# printed-frame model == paper model with phi -> phi + pi/2 (energy density)
h_pr = sp.expand((kc_pr[0]**2 + a * kc_pr[1]**2 + b * kc_pr[2]**2))
h_sw = sp.expand((kc_sw[0]**2 + a * kc_sw[1]**2 + b * kc_sw[2]**2))
shift_ok = sp.simplify(h_pr - h_sw.subs(phi, phi - sp.pi / 2).doit()) == 0
ev('eq:localbas', 'energy density of the printed-frame model equals the paper-frame one after '
   'phi -> phi - pi/2: %s  (so the printed frame only relabels the angle by pi/2)' % shift_ok)

# ============================================================================
# 3. constant curvature / torsion: from here on the paper's own (right-handed,
#    d1<->d2) frame is used, i.e. k = (k0 sin phi, k0 cos phi, tau0 + phi_s)
# ============================================================================
subc = {kap: k0, tau: tau0}
Kc_ = [x.subs(subc) for x in kc_sw]
F1x = sp.expand(-a * Kc_[1].diff(s) + (b - 1) * Kc_[0] * Kc_[2])
F2x = sp.expand(Kc_[0].diff(s) + (b - a) * Kc_[1] * Kc_[2])
f3x = sp.expand(b * Kc_[2].diff(s) + (a - 1) * Kc_[0] * Kc_[1])
lam2 = (1 - a) * k0**2 / b                           # lambda^2
PHISS = sp.solve(f3x, phi.diff(s, 2))[0]             # = (1-a) k0^2 sin cos / b
PHISSS = PHISS.diff(s).subs(phi.diff(s, 2), PHISS)


def red(e):
    """plain symbols, with phi_ss, phi_sss eliminated by the twist equation f3"""
    e = e.subs(phi.diff(s, 3), PHISSS).subs(phi.diff(s, 2), PHISS)
    return sp.expand(plain(e))


def tz(e):
    return tsimp(e) == 0


def prop(e1, e2, vars_=(ph, p, pp)):
    """e1 == c*e2 with c free of the dynamical variables (exact)"""
    q = sp.simplify(sp.expand_trig(e1) / sp.expand_trig(e2))
    return (not (q.free_symbols & set(vars_))) and q != 0, q


# eq:Krichhoff-helix-sg
sg_res = sp.simplify(sp.expand_trig(2 * PHISS + (a - 1) / b * k0**2 * sp.sin(2 * phi)))
# literal printed frame: its twist equation (d3 row of the projected moment balance)
f3_lit = six_pr[5].subs(subc).doit()
PHISS_lit = sp.solve(f3_lit, phi.diff(s, 2))[0]
sg_lit = sp.simplify(sp.expand_trig(2 * PHISS_lit - (a - 1) / b * k0**2 * sp.sin(2 * phi)))
ev('eq:Krichhoff-helix-sg', 'with u=2phi and f3: u_ss + (a-1)/b k0^2 sin u = %s ; in the literal '
   'printed frame instead u_ss - (a-1)/b k0^2 sin u = %s (u -> u + pi)' % (sg_res, sg_lit))
row('eq:Krichhoff-helix-sg', 'holds' if sg_res == 0 else 'fails', 'holds' if sg_res == 0 else 'fails',
    dimflag(uss, (a - 1) / b * k0**2 * sp.sin(uu)),
    'in the paper frame; literally printed frame gives u_ss - (a-1)/b k0^2 sin u = 0 (phi -> phi+pi/2); '
    'k0 and kappa_0 denote the same constant')

# ----------------------------------------------------------------------------
# eq:periodic : Jacobi functions as symbols with exact derivative rules
#   x = (k0/m) sqrt((1-a)/b) s = lam s / m,  m = MODULUS
#   sn' = cn dn, cn' = -sn dn, dn' = -m^2 sn cn, am' = dn, sin am = sn, cos am = cn
# ----------------------------------------------------------------------------
Sx, Cx, Dx, Ax = sp.symbols('sn cn dn am', real=True)
lam = k0 * sp.sqrt((1 - a) / b)
ELL_REL = [Cx**2 - (1 - Sx**2), Dx**2 - (1 - m**2 * Sx**2)]


def dds(e):
    dx = (sp.diff(e, Sx) * Cx * Dx - sp.diff(e, Cx) * Sx * Dx
          - sp.diff(e, Dx) * m**2 * Sx * Cx + sp.diff(e, Ax) * Dx)
    return dx * lam / m


def ell_zero(e):
    num = sp.expand(sp.numer(sp.together(sp.expand(e))))
    _, rem = sp.reduced(num, ELL_REL, Cx, Dx, Sx, m, k0, a, b, C0)
    return sp.simplify(rem) == 0, sp.factor(rem)


def f3_residual(phi_e, sinp, cosp):
    return dds(dds(phi_e)) - lam2 * sinp * cosp     # phi_ss - (1-a)k0^2/b sin cos


# printed profile  phi = 2 arccos sn  ==  pi - 2 am  (smooth lift)
phiP, sinP, cosP = sp.pi - 2 * Ax, 2 * Sx * Cx, Sx**2 - Cx**2
# corrected profile phi = arccos sn == pi/2 - am (smooth lift)
phiC, sinC, cosC = sp.pi / 2 - Ax, Cx, Sx
okP_phi, remP = ell_zero(f3_residual(phiP, sinP, cosP))
okP_u, _ = ell_zero(dds(dds(phiP)) + (a - 1) / b * k0**2 * sinP)        # as u: u_ss + (a-1)/b k0^2 sin u
okC_phi, _ = ell_zero(f3_residual(phiC, sinC, cosC))
ev('eq:periodic', 'phi = 2 arccos sn = pi - 2 am inserted in b phi_ss + (a-1) k0^2 sin phi cos phi: '
   'zero? %s (remainder %s); as u in u_ss + (a-1)/b k0^2 sin u: zero? %s ; '
   'phi = arccos sn = pi/2 - am in the phi-equation: zero? %s' % (okP_phi, remP, okP_u, okC_phi))

# numerical cross-check with mpmath (mpmath's sn takes the PARAMETER m^2)
na, nb, nk0, nt0, nm = mp.mpf('0.4'), mp.mpf('1.3'), mp.mpf('1.1'), mp.mpf('0.7'), mp.mpf('0.8')
nlam = nk0 * mp.sqrt((1 - na) / nb)


def phi_num(x_s, kind='C', param=False):
    par = nm if param else nm**2
    u = nlam * x_s / nm
    sn = mp.ellipfun('sn', u, m=par)
    am = mp.asin(sn) if abs(u) < mp.ellipk(par) else None
    # smooth lift via am = integral of dn
    am = mp.quad(lambda t: mp.ellipfun('dn', t, m=par), [0, u])
    return (mp.pi / 2 - am) if kind == 'C' else (mp.pi - 2 * am)


def resid_num(kind, param, x_s=mp.mpf('0.37')):
    f = lambda t: phi_num(t, kind, param)
    ph_ = f(x_s)
    return mp.diff(f, x_s, 2) - (1 - na) * nk0**2 / nb * mp.sin(ph_) * mp.cos(ph_)


rC_mod, rC_par, rP_mod = resid_num('C', False), resid_num('C', True), resid_num('P', False)
# the principal-branch arccos(sn) equals the lift on (-K, K)
xx = mp.mpf('0.9')
lift_ok = abs(mp.acos(mp.ellipfun('sn', nlam * xx / nm, m=nm**2)) - phi_num(xx, 'C')) < mp.mpf('1e-20')
ev('eq:periodic', 'mpmath (a,b,k0,m)=(0.4,1.3,1.1,0.8): residual of phi-equation for arccos sn with m '
   'as modulus: %s ; with m as parameter: %s ; for 2 arccos sn (modulus): %s ; '
   'arccos(sn)=pi/2-am on (-K,K): %s' % (mp.nstr(rC_mod, 3), mp.nstr(rC_par, 3),
                                          mp.nstr(rP_mod, 3), lift_ok))
row('eq:periodic', 'convention (u vs phi)', 'convention (u vs phi)',
    'ok [argument L^0]',
    'printed 2 arccos sn solves eq:sg for u = 2 phi; the twist is phi = arccos sn((k0/m) sqrt((1-a)/b) s, m) '
    '= pi/2 - am(...) (smooth lift), m the modulus (mpmath parameter m^2); for a>1 the argument is imaginary')

# period-d
Kp = mp.ellipk(nm**2)
dnum = mp.sqrt(nb / (1 - na)) / nk0 * 4 * nm * Kp
x1 = mp.mpf('0.23')
perC = [abs(mp.sin(phi_num(x1 + dnum, 'C')) - mp.sin(phi_num(x1, 'C'))),
        abs(mp.cos(phi_num(x1 + dnum, 'C')) - mp.cos(phi_num(x1, 'C'))),
        abs(mp.cos(phi_num(x1 + dnum / 2, 'C')) - mp.cos(phi_num(x1, 'C')))]
perP = abs(mp.cos(phi_num(x1 + dnum / 2, 'P')) - mp.cos(phi_num(x1, 'P')))
dphi_C = phi_num(dnum / 2, 'C') - phi_num(-dnum / 2, 'C')
dphi_P = phi_num(dnum / 2, 'P') - phi_num(-dnum / 2, 'P')
ev('period-d', 'corrected profile: |sin,cos phi(s+d) - (s)| = %s, %s (period d); cos phi(s+d/2)-cos phi(s) = %s '
   '(so d is the minimal period of the frame; sin^2 phi, phi_s have period d/2). Printed profile: '
   'cos phi(s+d/2)-cos phi(s) = %s, i.e. its period is d/2. Over one period d: Delta phi = %s (corrected), '
   '%s (printed)' % (mp.nstr(perC[0], 3), mp.nstr(perC[1], 3), mp.nstr(perC[2], 3), mp.nstr(perP, 3),
                     mp.nstr(dphi_C, 8), mp.nstr(dphi_P, 8)))
row('period-d', 'holds (for sn, period 4K in x)', 'holds (for phi = arccos sn)',
    dimflag(dd, sp.sqrt(b / (1 - a)) / k0 * 4 * m * Kc),
    'K(m) of MODULUS m (= mpmath ellipk(m^2)); for the printed profile 2 arccos sn the period would be d/2')

# ----------------------------------------------------------------------------
# eq:comb-1 .. eq:comb-5, eq:phi_s
# ----------------------------------------------------------------------------
k3c = tau0 + phi.diff(s)
f1s_c = F1.diff(s) + k0 * sp.cos(phi) * F3 - k3c * F2
f2s_c = F2.diff(s) + k3c * F1 - k0 * sp.sin(phi) * F3
f3s_c = F3.diff(s) + k0 * sp.sin(phi) * F2 - k0 * sp.cos(phi) * F1
comb1_pr = ((F1.diff(s) - k3c * F2 + k0 * F3 * sp.cos(phi)) * sp.sin(phi)
            + (F2.diff(s) + k3c * F2 - k0 * F3 * sp.sin(phi)) * sp.cos(phi))
comb1_ok = sp.sin(phi) * f1s_c + sp.cos(phi) * f2s_c
comb2_pr = (F1.diff(s) * sp.sin(phi) + F2.diff(s) * sp.cos(phi)
            + k3c * (F1 * sp.cos(phi) - F2 * sp.sin(phi)))
c1_diff = sp.factor(sp.expand(comb1_pr - comb2_pr))
c2_ok = sp.expand(comb1_ok - comb2_pr) == 0
ev('eq:comb-1', 'sin(phi)*f1s + cos(phi)*f2s - comb2 = %s (F3 cancels); printed comb1 - comb2 = %s'
   % (sp.expand(comb1_ok - comb2_pr), c1_diff))
row('eq:comb-1', 'typo', 'typo', dimflag(F1s, kk3 * Fb, k0 * Fc),
    'second bracket must be [F2_s + (tau0+phi_s) F1 - k0 F3 sin(phi)] (it is eq:f2s); '
    'printed comb-1 differs from comb-2 by (tau0+phi_s)(F2-F1)cos(phi)')
row('eq:comb-2', 'holds (from the corrected comb-1)' if c2_ok else 'fails', 'holds' if c2_ok else 'fails',
    dimflag(F1s, kk3 * Fa), 'sin(phi)*f1s + cos(phi)*f2s, F3 eliminated')

# comb-3: insert F1, F2 of eqs f1, f2 into comb-2
E2 = sp.expand(comb2_pr.subs({F1: F1x, F2: F2x}).doit())
E2p = sp.expand(plain(E2))
c3_true = (2 * b + 2 * (1 - a) * sp.cos(2 * ph)) * pp - (1 - a) * (2 * p + tau0)**2 * sp.sin(2 * ph)
c3_pr = (4 * b + 2 * (1 - a) * sp.cos(2 * ph)) * pp - (1 - a) * (2 * p + tau0)**2 * sp.sin(2 * ph)
ok3t, q3t = prop(E2p, c3_true)
ok3p, _ = prop(E2p, c3_pr)
ev('eq:comb-3', 'comb-2 with f1, f2 inserted = (%s) * {[2b + 2(1-a)cos2phi] phi_ss - (1-a)(2phi_s+tau0)^2 sin2phi}: %s ; '
   'proportional to the printed 4b form: %s' % (q3t, ok3t, ok3p))
row('eq:comb-3', 'fails', 'fails', dimflag(c3_pr),
    '[2b + 2(1-a) cos 2phi] phi_ss = (1-a)(2 phi_s + tau0)^2 sin 2phi  (2b, not 4b); only f1, f2 are '
    'needed (the text cites f2, f3)')

# comb-4 : eliminate phi_ss with f3
phiss_p = plain(PHISS)
c4_from_pr = sp.expand(c3_pr.subs(pp, phiss_p))
c4_from_true = sp.expand(c3_true.subs(pp, phiss_p))
c4_pr = (1 - a) * k0**2 * sp.sin(4 * ph) + 2 * b * (2 * k0**2 - 4 * p**2 - 4 * tau0 * p - tau0**2) * sp.sin(2 * ph)
c4_true = (1 - a) * k0**2 * sp.sin(4 * ph) + 2 * b * (k0**2 - 4 * p**2 - 4 * tau0 * p - tau0**2) * sp.sin(2 * ph)
ok4l, _ = prop(c4_from_pr, c4_pr)
ok4g, _ = prop(c4_from_true, c4_true)
ok4x, _ = prop(c4_from_true, c4_pr)
ev('eq:comb-4', 'printed comb-3 + f3 gives printed comb-4: %s ; true comb-3 + f3 gives the k0^2 form: %s ; '
   'true comb-3 gives printed comb-4: %s' % (ok4l, ok4g, ok4x))
row('eq:comb-4', 'holds' if ok4l else 'fails', 'fails' if not ok4x else 'holds', dimflag(c4_pr),
    '(1-a) k0^2 sin 4phi + 2b[k0^2 - 4phi_s^2 - 4 tau0 phi_s - tau0^2] sin 2phi = 0')

# eq:phi_s
I1 = b * phi.diff(s)**2 - (1 - a) * k0**2 * sp.sin(phi)**2
dI1 = sp.simplify(I1.diff(s).subs(phi.diff(s, 2), PHISS))
ev('eq:phi_s', 'd/ds[b phi_s^2 - (1-a) k0^2 sin^2 phi] on solutions of f3 = %s' % dI1)
row('eq:phi_s', 'holds' if dI1 == 0 else 'fails', 'holds' if dI1 == 0 else 'fails',
    dimflag(b * p**2, (1 - a) * k0**2 * sp.sin(ph)**2, C0), 'C0 ~ 1/L^2')

# eq:comb-5: divide comb-4 by 2 sin 2phi, replace phi_s^2 by (phi_s)
P2 = ((1 - a) * k0**2 * sp.sin(ph)**2 + C0) / b


def comb5_from(c4):
    red4 = sp.expand(sp.expand_trig(c4.subs(sp.sin(4 * ph), 2 * sp.sin(2 * ph) * sp.cos(2 * ph))
                                    / sp.sin(2 * ph)))
    red4 = sp.expand(sp.simplify(red4 / 2))
    red4 = red4.subs(p**2, P2)
    sol = sp.solve(red4, p)[0]
    return sp.expand(4 * b * tau0 * sol)


rhs5_pr = 3 * (1 - a) * k0**2 * sp.cos(2 * ph) + 2 * (b + a - 1) * k0**2 - 4 * C0 - b * tau0**2
rhs5_true = 3 * (1 - a) * k0**2 * sp.cos(2 * ph) + (b + 2 * a - 2) * k0**2 - 4 * C0 - b * tau0**2
c5l = comb5_from(c4_pr)
c5g = comb5_from(c4_true)
ok5l, ok5g = tz(c5l - rhs5_pr), tz(c5g - rhs5_true)
ev('eq:comb-5', 'from printed comb-4: 4 b tau0 phi_s = printed RHS: %s ; from the true comb-4: '
   '4 b tau0 phi_s = 3(1-a)k0^2 cos2phi + (b+2a-2)k0^2 - 4C0 - b tau0^2: %s' % (ok5l, ok5g))
row('eq:comb-5', 'holds' if ok5l else 'fails', 'fails' if (ok5g and not tz(rhs5_pr - rhs5_true)) else 'CHECK', dimflag(4 * b * tau0 * p, rhs5_pr),
    '4 b tau0 phi_s = 3(1-a) k0^2 cos 2phi + (b+2a-2) k0^2 - 4 C0 - b tau0^2 (needs sin 2phi != 0)')

# ----------------------------------------------------------------------------
# eq:comb-poll, eq:comb-coeff, eq:comb-poll2
# ----------------------------------------------------------------------------
X = sp.Symbol('X', real=True)     # X = cos 2phi


def poly_from(rhs5):
    """(4 b tau0 phi_s)^2 - RHS^2 with phi_s^2 from eq:phi_s, as polynomial in X = cos 2phi"""
    lhs = 16 * b**2 * tau0**2 * P2
    e = lhs - rhs5**2
    e = sp.expand(sp.expand_trig(e).subs(sp.sin(ph)**2, (1 - X) / 2).subs(sp.cos(2 * ph), X))
    e = e.subs(sp.cos(ph)**2, (1 + X) / 2)
    return sp.Poly(sp.expand(e), X)


Dpr = 2 * (b + a - 1) * k0**2 - 4 * C0 - b * tau0**2
Dtr = (b + 2 * a - 2) * k0**2 - 4 * C0 - b * tau0**2
A_pr = -9 * (1 - a)**2 * k0**4
B_pr = -8 * b * tau0**2 * (1 - a) * k0**2 - 6 * (1 - a) * k0**2 * Dpr
C_pr = 8 * b * tau0**2 * ((1 - a) * k0**2 + 2 * C0) - Dpr**2
B_tr = -8 * b * tau0**2 * (1 - a) * k0**2 - 6 * (1 - a) * k0**2 * Dtr
C_tr = 8 * b * tau0**2 * ((1 - a) * k0**2 + 2 * C0) - Dtr**2
Ppr, Ptr = poly_from(rhs5_pr), poly_from(rhs5_true)
cpr = Ppr.all_coeffs()
ctr = Ptr.all_coeffs()
okA_l = sp.expand(cpr[0] - A_pr) == 0
okB_l = sp.expand(cpr[1] - B_pr) == 0
okC_l = sp.expand(cpr[2] - C_pr) == 0
okA_g = sp.expand(ctr[0] - A_pr) == 0
okB_g = sp.expand(ctr[1] - B_pr) == 0
okC_g = sp.expand(ctr[2] - C_pr) == 0
okBt = sp.expand(ctr[1] - B_tr) == 0
okCt = sp.expand(ctr[2] - C_tr) == 0
ev('eq:comb-coeff', 'squared printed comb-5: A,B,C = printed: %s,%s,%s ; squared true comb-5: A,B,C = printed: '
   '%s,%s,%s ; = (printed formulas with D -> (b+2a-2)k0^2-4C0-b tau0^2): B %s, C %s'
   % (okA_l, okB_l, okC_l, okA_g, okB_g, okC_g, okBt, okCt))
row('eq:comb-poll', 'holds', 'holds (form; coefficients see below)', dimflag(Asym * X**2 + Bsym * X + Csym),
    'squaring can only add roots; it is a necessary condition')
row('eq:comb-coeff', 'holds' if okA_l and okB_l and okC_l else 'fails',
    'fails', 'ok [L^-4] (A, B, C)', 'see :A :B :C')
row('eq:comb-coeff:A', 'holds' if okA_l else 'fails', 'holds' if okA_g else 'fails',
    dimflag(Asym, A_pr), 'A = -9(1-a)^2 k0^4')
row('eq:comb-coeff:B', 'holds' if okB_l else 'fails', 'holds' if okB_g else 'fails',
    dimflag(Bsym, B_pr), 'B = -8b tau0^2 (1-a) k0^2 - 6(1-a) k0^2 D,  D = (b+2a-2)k0^2 - 4C0 - b tau0^2')
row('eq:comb-coeff:C', 'holds' if okC_l else 'fails', 'holds' if okC_g else 'fails',
    dimflag(Csym, C_pr), 'C = 8b tau0^2 [(1-a) k0^2 + 2C0] - D^2,  same D')

poll2 = (-Asym * sp.sin(2 * ph)**2 - 2 * Bsym * sp.sin(ph)**2 + Asym + Bsym + Csym
         - (Asym * sp.cos(2 * ph)**2 + Bsym * sp.cos(2 * ph) + Csym))
okp2 = tz(poll2)
ev('eq:comb-poll2', 'A cos^2 2phi + B cos 2phi + C == -A sin^2 2phi - 2B sin^2 phi + A+B+C identically: %s' % okp2)
row('eq:comb-poll2', 'holds' if okp2 else 'fails', 'holds' if okp2 else 'fails',
    dimflag(Asym * sp.sin(2 * ph)**2, Bsym, Csym), 'trigonometric identity')

# ----------------------------------------------------------------------------
# eq:dens with the C0 printed after it
# ----------------------------------------------------------------------------
C0d = (1 - a) / b * k0**2 * (mp_ / m)**2
dens_C = ell_zero(dds(phiC)**2 - lam2 * sinC**2 - C0d)[0]
# printed profile: phi_s^2 - lam2 sin^2 phi is not even constant
gP = sp.expand(dds(phiP)**2 - lam2 * sinP**2)
_, remg = sp.reduced(sp.expand(sp.numer(sp.together(gP))), ELL_REL, Cx, Dx, Sx, m, k0, a, b)
dens_P_const = not (sp.expand(remg).has(Sx))
ev('eq:dens', 'phi = arccos sn: phi_s^2 = (1-a)/b k0^2 sin^2 phi + (1-a)/b k0^2 (m\'/m)^2 exactly: %s ; '
   'for the printed 2 arccos sn, phi_s^2 - (1-a)/b k0^2 sin^2 phi = %s (not constant: %s). '
   'Comparing with eq:phi_s: C0(dens) = C0(phi_s)/b.' % (dens_C, sp.factor(remg), not dens_P_const))
row('eq:dens', 'convention', 'holds (for phi = arccos sn)', dimflag(p**2, lam2 * sp.sin(ph)**2, C0d),
    'it is eq:phi_s divided by b, so its C0 is C0(phi_s)/b (silently renamed); it holds for the corrected '
    'profile, not for the printed 2 arccos sn')

# ----------------------------------------------------------------------------
# compatibility conditions
# ----------------------------------------------------------------------------
Y = sp.Symbol('Y', real=True)        # Y = sin^2 phi ; sin^2 2phi = 4Y(1-Y)
polyY = sp.Poly(sp.expand(-Asym * 4 * Y * (1 - Y) - 2 * Bsym * Y + Asym + Bsym + Csym), Y)
ev('eq:compat-cond', 'comb-poll2 as a polynomial in Y = sin^2 phi: %s ; for a non-constant phi, Y sweeps an '
   'interval, so identical vanishing <=> all coefficients vanish <=> A = B = C = 0. '
   'With A = -9(1-a)^2 k0^4 this is impossible unless a = 1 or k0 = 0. B=-2A removes only the Y term.'
   % polyY.all_coeffs())
rr = sp.Symbol('r', positive=True)    # r = (m'/m)^2
row('eq:compat-cond', 'fails', 'fails', dimflag(Asym + Bsym + Csym, 3 * rr),
    'identical vanishing requires A = 0, B = 0, C = 0 (the second printed condition is '
    'L^-4 = L^0; eq:dens only trades sin^2 phi for phi_s^2 and creates no freedom)')

solB = sp.solve([sp.Eq(Bsym, -2 * Asym), sp.Eq(Asym + Bsym + Csym, 3 * rr)], [Bsym, Csym])
cc2_correct = sp.Eq(Csym, solB[Csym])
cc2_pr_ok = sp.simplify(solB[Csym] - Asym * (1 + 3 * rr)) == 0
ev('eq:compat-cond2', 'from eq:compat-cond: %s ; printed C = A(1+3r) equivalent: %s' % (cc2_correct, cc2_pr_ok))
row('eq:compat-cond2', 'fails', 'fails', dimflag(Csym, Asym * (1 + 3 * rr)) + ' (printed); C = A + 3r is INHOMOG',
    'from compat-cond it would be C = A + 3(m\'/m)^2 (itself inhomogeneous); the true requirement is A = B = C = 0')

C0s = sp.Symbol('C0s')
c0_from_pr = sp.solve(sp.Eq(B_pr.subs(C0, C0s), -2 * A_pr), C0s)[0]
c0_from_tr = sp.solve(sp.Eq(B_tr.subs(C0, C0s), -2 * A_pr), C0s)[0]
c0_printed = b * tau0**2 / 12 + ((1 - a) / 4 + b / 2) * k0**2
ok_cc3_l = sp.simplify(c0_from_pr - c0_printed) == 0
ev('eq:compat-cond3', 'B=-2A (printed B) => C0 = %s ; equals printed: %s. With the true B: C0 = %s. '
   'The first equality identifies C0(phi_s) with (1-a)/b k0^2 (m\'/m)^2 = C0(dens) = C0(phi_s)/b.'
   % (sp.expand(c0_from_pr), ok_cc3_l, sp.expand(c0_from_tr)))
row('eq:compat-cond3 (1st =)', 'convention', 'convention',
    dimflag(C0, (1 - a) / b * k0**2 * rr),
    'C0 of eq:phi_s is (1-a) k0^2 (m\'/m)^2 (b times the C0 of eq:dens)')
row('eq:compat-cond3 (2nd =)', 'holds' if ok_cc3_l else 'fails', 'fails',
    dimflag(C0, b * tau0**2 / 12, k0**2),
    'with the corrected B, B=-2A gives C0 = b tau0^2/12 + (b+1-a) k0^2/4; but B=-2A is not the right '
    'condition: A=B=C=0 has no solution for a != 1, k0 != 0')

# ----------------------------------------------------------------------------
# the unlabelled quartic for k0
# ----------------------------------------------------------------------------
Qp = (sp.Rational(27, 4) * (b - a) * (2 * b - a + 1) * k0**4
      + tau0**2 * (4 * b * (2 * b - a + 1) + sp.Rational(9, 4) * b**2 * (1 - a)) * k0**2
      - sp.Rational(1, 3) * b**2 * tau0**4)


def quartic_candidate(Cexpr, c0val, rval, form='mult'):
    if form == 'mult':
        e = Cexpr - A_pr * (1 + 3 * rr)
    else:
        e = Cexpr - A_pr - 3 * rr
    e = e.subs(rr, rval).subs(C0, c0val)
    return sp.factor(sp.together(sp.expand(e)))


def proportional_to_Qp(e):
    q = sp.factor(sp.simplify(e / Qp))
    return not (q.free_symbols & {k0, tau0}), q


cands = {
    'Q1 printed route: C_pr = A(1+3r), C0 = cc3 value, r = b C0/((1-a)k0^2)':
        quartic_candidate(C_pr, c0_printed, b * C0 / ((1 - a) * k0**2)),
    'Q2 printed C_pr = A(1+3r), r = C0/((1-a)k0^2)':
        quartic_candidate(C_pr, c0_printed, C0 / ((1 - a) * k0**2)),
    'Q3 C_pr = A + 3r (what compat-cond implies), r = b C0/((1-a)k0^2)':
        quartic_candidate(C_pr, c0_printed, b * C0 / ((1 - a) * k0**2), form='add'),
    'Q4 corrected B,C: C_tr = A(1+3r), C0 from B_tr=-2A, r = C0/((1-a)k0^2)':
        quartic_candidate(C_tr, c0_from_tr, C0 / ((1 - a) * k0**2)),
}
def nice(e, numer=True):
    e = sp.expand(sp.numer(sp.together(e))) if numer else sp.expand(e)
    c = sp.Poly(e, k0).as_dict()
    return ' + '.join('(%s)*k0^%d' % (sp.factor(v), kk[0]) for kk, v in sorted(c.items(), reverse=True))


Q1num = sp.expand(sp.numer(sp.together(cands[list(cands)[0]])))
Q1nice = nice(Q1num / (36 * b), numer=False)
quart_hits = []
for nm_, e in cands.items():
    okq, q = proportional_to_Qp(e)
    quart_hits.append(okq)
    num_e = sp.numer(sp.together(e))
    ev('quartic-k0', '%s  ->  numerator %s ; proportional to the printed quartic: %s'
       % (nm_, nice(num_e), okq))
row('quartic-k0', 'fails' if not any(quart_hits) else 'holds', 'fails',
    dimflag(Qp),
    'the printed route (Q1) gives, up to a positive factor, %s = 0; moot anyway since '
    'the true compatibility condition is A = B = C = 0' % Q1nice)

# positivity of the roots k0^2 of the printed quartic
Z = sp.Symbol('Z')     # Z = k0^2
QZ = sp.Poly(sp.expand(Qp.subs(k0, sp.sqrt(Z))), Z)
al_, be_, ga_ = QZ.all_coeffs()
disc = sp.factor(be_**2 - 4 * al_ * ga_)
ex1 = {a: sp.Rational(9, 10), b: sp.Rational(1, 10), tau0: 1}
ex2 = {a: 0, b: 1, tau0: 1}
r1 = sp.Poly(QZ.as_expr().subs(ex1), Z).nroots()
r2 = sp.Poly(QZ.as_expr().subs(ex2), Z).nroots()
ev('quartic-k0-positive', 'in Z = k0^2: alpha = %s, beta = %s, gamma = %s (<0); discriminant = %s. '
   '(a,b,tau0)=(9/10,1/10,1): disc = %s, roots Z = %s (complex: no real k0). '
   '(a,b,tau0)=(0,1,1): roots Z = %s (one negative).' %
   (sp.factor(al_), sp.factor(be_), ga_, disc, disc.subs(ex1), r1, r2))
row('quartic-k0-positive', 'fails', 'fails', 'n/a',
    'false: for b > a the product of the roots is gamma/alpha < 0 (one root k0^2 < 0); for b < a the '
    'roots can be complex, e.g. a = 9/10, b = 1/10, tau0 = 1: k0^2 = %s, no real k0 at all'
    % ', '.join(sp.sstr(sp.N(x, 5)) for x in r1))

# ----------------------------------------------------------------------------
# kink
# ----------------------------------------------------------------------------
s0s = sp.Symbol('s_0', positive=True)


def f3res_expr(phi_e):
    return sp.simplify(phi_e.diff(s, 2) - lam2 * sp.sin(phi_e) * sp.cos(phi_e))


kink_pr = sp.atan(sp.exp(s / s0s))
res_kpr = sp.factor(sp.simplify(sp.expand_trig(f3res_expr(kink_pr)).rewrite(sp.exp)))
# is there an s0 making it vanish?  the residual must vanish at two different s
sol_kpr = sp.solve([res_kpr.subs(s, 0), res_kpr.subs(s, s0s)], s0s, dict=True)
kink_c = 2 * sp.atan(sp.exp(s / s0s))
res_kc = sp.simplify(sp.expand_trig(f3res_expr(kink_c)).subs(s0s, 1 / lam))
Ckink = sp.simplify(sp.expand_trig(kink_c.diff(s)**2 - lam2 * sp.sin(kink_c)**2).subs(s0s, 1 / lam))
ev('kink', 'phi = arctan e^{s/s0}: phi_ss - (1-a)/b k0^2 sin cos = %s ; an s0 making it vanish at s=0 and '
   's=s0: %s. phi = 2 arctan e^{s/s0} with s0 = (1/k0) sqrt(b/(1-a)): residual %s, and '
   'phi_s^2 - (1-a)/b k0^2 sin^2 phi = %s (C0 = 0)' % (res_kpr, sol_kpr, res_kc, Ckink))
row('kink', 'fails', 'fails', 'ok [L^0 argument]',
    'phi = 2 arctan e^{s/s0} (u = 4 arctan e^{s/s0}), s0 = (1/k0) sqrt(b/(1-a)); the printed arctan e^{s/s0} '
    'solves the equation for no s0')
row('kink-s0-first', 'fails', 'fails', dimflag(s0, b / ((1 - a) * k0)) + ' (value wrong)',
    's0 = (1/k0) sqrt(b/(1-a)); b/((1-a)k0) agrees only if b = 1-a')
row('kink-s0-energy', 'holds', 'holds', dimflag(s0, sp.sqrt(b / (1 - a)) / k0),
    'correct kink width (for 2 arctan e^{s/s0}); the lattice argument is s/(m s0); contradicts kink-s0-first')
row('kink-incompatible', 'holds (given compat-cond3 and a<1, b>0)', 'holds (conclusion only)', 'n/a',
    'C0 = 0 for the kink is right; but the true reason is A = -9(1-a)^2 k0^4 != 0 (no non-constant phi is '
    'compatible); the step via compat-cond3 rests on failed equations. With k0 = 0 f3 gives phi_ss = 0 (correct)')

# ----------------------------------------------------------------------------
# energy
# ----------------------------------------------------------------------------
h_paper = sp.Rational(1, 2) * (b * (tau0 + p)**2 + (1 - a) * k0**2 * sp.sin(ph)**2 + a * k0**2)
h_model = plain(sp.Rational(1, 2) * (Kc_[0]**2 + a * Kc_[1]**2 + b * Kc_[2]**2))
h_lit = plain(sp.Rational(1, 2) * (kc_pr[0]**2 + a * kc_pr[1]**2 + b * kc_pr[2]**2)).subs(subc)
ok_h = tz(h_paper - h_model)
EL = sp.expand(sp.diff(h_paper, p).subs(p, phi.diff(s)).subs(ph, phi).diff(s)
               - sp.diff(h_paper, ph).subs(p, phi.diff(s)).subs(ph, phi))
ok_EL = same_eq(EL, -f3x) or same_eq(EL, f3x)
ev('helix1', 'h = 1/2(k1^2 + a k2^2 + b k3^2) with the paper\'s k: %s ; Euler-Lagrange of h is eq:f3: %s ; '
   'in the literal printed frame h = %s' % (ok_h, ok_EL, sp.factor(sp.expand(h_lit))))
row('helix1', 'holds' if ok_h else 'fails', 'holds' if ok_h else 'fails', dimflag(h_paper),
    'paper frame; its Euler-Lagrange equation is eq:f3 (text: "eqn.(13)"). Literal printed frame: '
    '1/2[b(tau0+phi_s)^2 + (a-1) k0^2 sin^2 phi + k0^2]')

# exact energy over one period d = 2l of phi = pi/2 - am(lam s/m, m)
Km, Em = mp.ellipk(nm**2), mp.ellipe(nm**2)
nmp = mp.sqrt(1 - nm**2)
l_num = dnum / 2


def h_num(x_s, kind='C'):
    f = lambda t: phi_num(t, kind)
    ph_ = f(x_s)
    ps = mp.diff(f, x_s)
    return 0.5 * (nb * (nt0 + ps)**2 + (1 - na) * nk0**2 * mp.sin(ph_)**2 + na * nk0**2)


# integrand is analytic; dn, cn used directly for speed
def h_fast(x_s):
    u = nlam * x_s / nm
    sn, cn, dn = (mp.ellipfun(k_, u, m=nm**2) for k_ in ('sn', 'cn', 'dn'))
    ps = -nlam / nm * dn
    return 0.5 * (nb * (nt0 + ps)**2 + (1 - na) * nk0**2 * cn**2 + na * nk0**2)


E_num = mp.quad(h_fast, mp.linspace(-l_num, l_num, 9))
E_exact = (l_num * (nb * nt0**2 + na * nk0**2) + nb * nt0 * (-2 * mp.pi)
           + 2 * nk0 * mp.sqrt(nb * (1 - na)) / nm * (2 * Em - nmp**2 * Km))
E_paper = (l_num * (nb * nt0**2 + na * nk0**2) + 2 * nt0 * (-2 * mp.pi)
           + nk0 / nm * mp.sqrt((1 - na) / nb) * (Em - nmp**2 * Km / 3))
# the two elliptic integrals used
Idn = mp.quad(lambda x_: mp.ellipfun('dn', x_, m=nm**2)**2, [0, Km, 2 * Km, 3 * Km, 4 * Km])
Icn = mp.quad(lambda x_: mp.ellipfun('cn', x_, m=nm**2)**2, [0, Km, 2 * Km, 3 * Km, 4 * Km])
ev('eq:E-periodic', '(a,b,k0,tau0,m)=(0.4,1.3,1.1,0.7,0.8): quadrature of h over [-l,l], 2l=d: %s ; exact '
   'formula: %s ; paper: %s. Checks: int_0^4K dn^2 = %s vs 4E = %s; int_0^4K cn^2 = %s vs 4(E-m\'^2K)/m^2 = %s'
   % (mp.nstr(E_num, 15), mp.nstr(E_exact, 15), mp.nstr(E_paper, 15), mp.nstr(Idn, 12), mp.nstr(4 * Em, 12),
      mp.nstr(Icn, 12), mp.nstr(4 * (Em - nmp**2 * Km) / nm**2, 12)))
row('eq:E-periodic', 'fails', 'fails',
    dimflag(ll * (b * tau0**2 + a * k0**2), 2 * tau0, k0 / m * sp.sqrt((1 - a) / b) * Ec),
    'E = l(b tau0^2 + a k0^2) + b tau0 [phi(l)-phi(-l)] + (2 k0 sqrt(b(1-a))/m) (2E(m) - m\'^2 K(m)), '
    'with l = 2mK(m) sqrt(b/(1-a))/k0 and phi(l)-phi(-l) = -2 pi for pi/2 - am (+2 pi for the mirror pi/2 + am), K, E of modulus m; the paper has 2 tau0 '
    'for b tau0 and (k0/m)sqrt((1-a)/b)(E - m\'^2 K/3) for the elliptic part')
row('helix3', 'holds (over length 2l = d)', 'holds', dimflag(ll * (b * tau0**2 + a * k0**2)),
    'the text says "for length l": l(b tau0^2 + a k0^2) is the energy of length 2l = d (phi = 0)')

# energy inequality
mm = [mp.mpf(x) / 100 for x in range(1, 100)]
minpos = min(mp.ellipe(q**2) - (1 - q**2) * mp.ellipk(q**2) / 3 for q in mm)
fmin = min((2 * mp.ellipe(q**2) - (1 - q**2) * mp.ellipk(q**2)) / q for q in mm)
ev('energy-inequality', 'E(m) - m\'^2K(m)/3 > 0 on (0,1) (min over grid %s), so the elliptic term on the left '
   'is > 0 while -(1/3)(k0^2/m)((1-a)/b) d < 0: the first "<=" cannot hold. (2E - m\'^2K)/m >= %s on the grid '
   '(-> 2 as m -> 1)' % (mp.nstr(minpos, 6), mp.nstr(fmin, 6)))
row('energy-inequality', 'fails', 'fails',
    dimflag(2 * tau0, k0 / m * sp.sqrt((1 - a) / b) * Ec, 4 * sp.pi * tau0, k0**2 / m * (1 - a) / b * dd),
    'E_twist < E_no-twist  <=>  b tau0 Delta_phi + (2k0 sqrt(b(1-a))/m)(2E - m\'^2K) < 0, i.e. (choosing '
    'Delta_phi = -2 pi sgn tau0) pi b abs(tau0) > (k0 sqrt(b(1-a))/m)(2E(m) - m\'^2K(m)); moot: the lattice '
    'is not an equilibrium')

# ============================================================================
# 4. central question: all six scalar equations, forces (incl. F3) eliminated
# ============================================================================
# cos(phi)*f1s - sin(phi)*f2s isolates F3:
F3x = (k3c * (F1 * sp.sin(phi) + F2 * sp.cos(phi)) - F1.diff(s) * sp.cos(phi)
       + F2.diff(s) * sp.sin(phi)) / k0
chk_F3 = sp.simplify(sp.cos(phi) * f1s_c - sp.sin(phi) * f2s_c - k0 * (F3 - F3x)) == 0
subsF = {F1: F1x, F2: F2x}
R1 = red(comb2_pr.subs(subsF).doit())                       # = sin f1s + cos f2s
R2 = red(f3s_c.subs(F3, F3x).subs(subsF).doit())            # f3s with F3 eliminated
R1f = sp.factor(sp.expand(tsimp(sp.expand_trig(R1)) if False else sp.trigsimp(R1)))
Gbr = b * (2 * p + tau0)**2 - k0**2 * (b + (1 - a) * sp.cos(2 * ph))
okR1, qR1 = prop(R1, (1 - a) * k0 * sp.sin(2 * ph) * Gbr)
# derivative of the bracket along solutions of f3
Gs = Gbr.subs({ph: phi, p: phi.diff(s)})
dG = sp.factor(sp.trigsimp(red(Gs.diff(s))))
okdG, qdG = prop(dG, (1 - a) * k0**2 * sp.sin(2 * ph) * (3 * p + tau0))
R2s = sp.factor(sp.trigsimp(R2))
# constant solutions phi = n pi/2
const_ok = []
for n_ in range(4):
    vals = {ph: n_ * sp.pi / 2, p: 0, pp: 0}
    const_ok.append((sp.simplify(R1.subs(vals)) == 0, sp.simplify(R2.subs(vals)) == 0,
                     sp.simplify(plain(f3x).subs(vals)) == 0))
# F3 for the constant solutions
F3_0 = sp.simplify(plain(F3x.subs(subsF).doit()).subs({ph: 0, p: 0, pp: 0}))
F3_90 = sp.simplify(plain(F3x.subs(subsF).doit()).subs({ph: sp.pi / 2, p: 0, pp: 0}))
ev('central-claim', 'cos(phi) f1s - sin(phi) f2s gives F3 = [(tau0+phi_s)(F1 sin + F2 cos) - F1_s cos + F2_s sin]/k0: %s' % chk_F3)
ev('central-claim', 'R1 := sin f1s + cos f2s (F1,F2 from f1,f2; phi_ss from f3) = (%s) * (1-a) k0 sin2phi * '
   '[b(2phi_s+tau0)^2 - k0^2(b + (1-a) cos2phi)]: %s' % (qR1, okR1))
ev('central-claim', 'd/ds of that bracket on solutions of f3 = (%s) * (1-a) k0^2 sin2phi (3 phi_s + tau0): %s'
   % (qdG, okdG))
ev('central-claim', 'R2 := f3s with F3 eliminated, reduced by f3: %s' % R2s)
ev('central-claim', 'phi = n pi/2 (n=0..3): (R1=0, R2=0, f3=0) = %s ; F3 = %s (phi=0), %s (phi=pi/2)'
   % (const_ok, F3_0, F3_90))
G2br = (b * p * (2 * p + tau0)**2 - b * k0**2 * (p + tau0)
        - (1 - a) * k0**2 * (4 * p + tau0) * sp.cos(2 * ph))
okR2, qR2 = prop(R2, (1 - a) * sp.sin(2 * ph) * G2br)
ev('central-claim', 'R2 = (%s) * (1-a) sin2phi * [b phi_s (2phi_s+tau0)^2 - b k0^2 (phi_s+tau0) '
   '- (1-a) k0^2 (4phi_s+tau0) cos2phi]: %s' % (qR2, okR2))
# on the R1 branch, R2's bracket collapses
G2_on_G1 = sp.factor(sp.expand(G2br - p * Gbr))
ev('central-claim', 'G2 - phi_s*G1 = %s, so G1 = G2 = 0 with 3phi_s + tau0 = 0 forces tau0 = 0 = phi_s'
   % G2_on_G1)

# symmetric rod (claim A): a = 1, phi = w1 s + c1, all six satisfied?
w1, c1 = sp.symbols('omega c1', real=True)
linphi = {phi: w1 * s + c1}
R1a = sp.simplify(comb2_pr.subs(subsF).doit().subs(a, 1).subs(linphi).doit())
R2a = sp.simplify(f3s_c.subs(F3, F3x).subs(subsF).doit().subs(a, 1).subs(linphi).doit())
f3a = sp.simplify(f3x.subs(a, 1).subs(linphi).doit())
ev('claim-A', 'a = 1, phi = omega s + c1: f3 residual %s, R1 %s, R2 %s (all six satisfied for any omega, '
   'k0, tau0); for a = 1, f3 is b (tau0 + phi_s)_s = 0' % (f3a, R1a, R2a))
row('claim-A', 'holds', 'holds' if (R1a == 0 and R2a == 0 and f3a == 0) else 'fails', 'n/a',
    'a = 1: phi = omega s + c1 (any constant omega, incl. 0) solves all six equations')
row('claim-B', 'fails', 'fails', 'n/a',
    'for a != 1, k0 != 0 (constant k0, tau0) the only twist profiles compatible with all six equations '
    'are phi = n pi/2; the elliptic profile is not an equilibrium')

# numerical demonstration with the paper's own recipe
na2, nb2, nt2 = sp.Rational(1, 2), sp.Integer(1), sp.Integer(1)
Zr = [z for z in sp.Poly(QZ.as_expr().subs({a: na2, b: nb2, tau0: nt2}), Z).nroots() if z.is_real and z > 0][0]
k0v = sp.sqrt(Zr)
C0v = c0_printed.subs({a: na2, b: nb2, tau0: nt2, k0: k0v})
rv = nb2 * C0v / ((1 - na2) * k0v**2)         # (m'/m)^2 from the first equality of compat-cond3
mv = 1 / sp.sqrt(1 + rv)
numsub = {a: na2, b: nb2, tau0: nt2, k0: k0v, m: mv}
res_pts = []
for sv in (mp.mpf('0.3'), mp.mpf('1.1')):
    lamv = mp.mpf(sp.N(lam.subs(numsub), 30))
    u = lamv * sv / mp.mpf(sp.N(mv, 30))
    snv, cnv, dnv = (mp.ellipfun(k_, u, m=mp.mpf(sp.N(mv**2, 30))) for k_ in ('sn', 'cn', 'dn'))
    phv = mp.pi / 2 - mp.quad(lambda t: mp.ellipfun('dn', t, m=mp.mpf(sp.N(mv**2, 30))), [0, u])
    pv = -lamv / mp.mpf(sp.N(mv, 30)) * dnv
    sub_n = {ph: sp.Float(str(phv), 30), p: sp.Float(str(pv), 30)}
    res_pts.append((sp.N(R1.subs(numsub).subs(sub_n), 6), sp.N(R2.subs(numsub).subs(sub_n), 6)))
ev('central-claim', 'paper recipe (a,b,tau0)=(1/2,1,1): printed quartic -> k0^2 = %s, compat-cond3 -> C0 = %s, '
   'm = %s. Along phi = arccos sn: (R1, R2) at s=0.3, 1.1: %s (should be 0)'
   % (sp.N(Zr, 8), sp.N(C0v, 8), sp.N(mv, 8), res_pts))
row('central-claim', 'fails', 'fails', 'n/a',
    'eliminating F1, F2 (f1, f2) and F3 (cos f1s - sin f2s) leaves, besides f3: '
    '(1-a) sin2phi [b(2phi_s+tau0)^2 - k0^2(b+(1-a)cos2phi)] = 0 and '
    '(1-a) sin2phi [b phi_s(2phi_s+tau0)^2 - b k0^2(phi_s+tau0) - (1-a)k0^2(4phi_s+tau0)cos2phi] = 0; '
    'only phi = n pi/2 survives')

# ============================================================================
# output
# ============================================================================
ORDER = ['eq:fren-ser', 'eq:localbas', 'eq:torque', 'eq:Helast', 'eq:Kirchhoff-m', 'eq:kappa_0',
         'eq:Krichhoff-helix-f1s', 'eq:Krichhoff-helix-f2s', 'eq:Krichhoff-helix-f3s',
         'eq:Krichhoff-helix-f1', 'eq:Krichhoff-helix-f2', 'eq:Krichhoff-helix-f3',
         'eq:Krichhoff-helix-sg', 'eq:periodic', 'period-d', 'eq:comb-1', 'eq:comb-2', 'eq:comb-3',
         'eq:comb-4', 'eq:phi_s', 'eq:comb-5', 'eq:comb-poll', 'eq:comb-coeff', 'eq:comb-coeff:A',
         'eq:comb-coeff:B', 'eq:comb-coeff:C', 'eq:comb-poll2', 'eq:dens', 'eq:compat-cond',
         'eq:compat-cond2', 'eq:compat-cond3 (1st =)', 'eq:compat-cond3 (2nd =)', 'quartic-k0',
         'quartic-k0-positive', 'kink', 'kink-s0-first', 'kink-s0-energy', 'kink-incompatible',
         'helix1', 'eq:E-periodic', 'helix3', 'energy-inequality', 'claim-A', 'claim-B', 'central-claim']

CENTRAL = """\
**Central question.** With constant k0 != 0, tau0 and a != 1, write F1, F2 from eqs f1, f2; the
combination sin(phi) f1s + cos(phi) f2s (= comb-2) contains no F3, and cos(phi) f1s - sin(phi) f2s
gives F3 = [(tau0+phi_s)(F1 sin phi + F2 cos phi) - F1_s cos phi + F2_s sin phi]/k0. Inserting this
F3 into f3s, the six scalar equations are equivalent to eq:f3 plus the two conditions (phi_ss
eliminated with f3, exact sympy factorisations)

    R1 = -(1-a) k0 sin2phi [ b(2phi_s+tau0)^2 - k0^2 (b + (1-a) cos2phi) ] / (2b) = 0,
    R2 = -(1-a) sin2phi [ b phi_s (2phi_s+tau0)^2 - b k0^2 (phi_s+tau0)
                          - (1-a) k0^2 (4phi_s+tau0) cos2phi ] / b = 0.

The paper never uses f3s (R2), and its comb-3 is off by 2b phi_ss. A solution of f3 is analytic, so
if it is not constant, sin2phi has only isolated zeros and the bracket G1 of R1 must vanish
identically. On solutions of f3, d G1/ds = 2(1-a) k0^2 sin2phi (3phi_s + tau0), so phi_s = -tau0/3.
Then phi_ss = 0, and f3 forces sin2phi = 0, a contradiction. (The paper's route gives the same
result once corrected: A = -9(1-a)^2 k0^4 != 0, so cos2phi could take at most two values.)
**The only twist profiles compatible with all six equations are the constants phi = n pi/2.** They
work for every k0, tau0, with F = (0, (b-a) k0 tau0, (b-a) tau0^2) for phi = 0 and
F = ((b-1) k0 tau0, 0, (b-1) tau0^2) for phi = pi/2. The soliton lattice solves the twist equation
f3 (as phi = arccos sn, not 2 arccos sn), but it is not an equilibrium of the rod. Neither is the kink.
Run numerically with the paper's own recipe (quartic -> k0, compat-cond3 -> C0 -> m), both residuals
R1 and R2 are non-zero. The claim holds only for a = 1 (claim A): there phi = omega s + c solves all six.
"""

CONV = """\
Conventions of this check. The printed frame (eq:localbas) is left-handed, and every later equation
of the paper holds in the right-handed frame with d1 and d2 exchanged (d1 = n cos phi + b sin phi,
d2 = -n sin phi + b cos phi, d3 = t). GLOBAL verdicts after eq:kappa_0 are therefore judged in that
frame. In the printed frame every such entry holds after phi -> phi + pi/2 (the stiffness-a axis turns
by pi/2), and no conclusion changes. m is the MODULUS of sn, K, E (mpmath parameter m^2).
C0 is the constant of eq:phi_s (b phi_s^2 = (1-a) k0^2 sin^2 phi + C0) unless stated otherwise.
Dimension column: 'ok [L^n]' means all terms ~ L^n (F ~ 1/L^2 in units of the bending stiffness).
"""

LEAD = """\
**Against the lead engineer's reading.** Confirmed: the left-handed eq:localbas, with eq:kappa_0 and
the six equations holding in the right-handed d1<->d2 frame; the comb-1 typo (F1 belongs in the second
bracket); 2b for 4b in comb-3; k0^2 for 2k0^2 in comb-4; (b+2a-2)k0^2 in comb-5; B and C wrong and A
right; eq:periodic solving for u = 2phi; C0(dens) = C0(phi_s)/b; compat-cond needing A = B = C = 0;
C = A + 3(m'/m)^2 for compat-cond2; the quartic not following; phi = n pi/2 as the only survivors.
Refinements:
(i) The printed frame is not wrong physics. It is the paper's model with phi -> phi + pi/2. The six
printed equations also hold literally in it if k -> -k, and eq:sg then changes sign.
(ii) compat-cond3 splits in two. The first equality is a convention slip (it equates C0(phi_s) with
C0(dens)); the second follows locally. With the corrected B it would read C0 = b tau0^2/12 + (b+1-a) k0^2/4.
(iii) The paper never imposes f3s. After eliminating F3 this equation gives a second, independent
obstruction, R2. The direct argument (d G1/ds ~ sin2phi (3phi_s + tau0)) does not need the division
by sin 2phi or the squaring step. phi = n pi/2 are genuine equilibria.
(iv) Extra failures the lead did not list: the kink must be 2 arctan e^{s/s0}, and the two s0 values
disagree. eq:E-periodic is wrong (exact value in the table). The energy inequality is false because
E - m'^2 K/3 > 0. The printed quartic can have no real root at all (a = 9/10, b = 1/10).
"""


def main():
    out = []
    out.append('# Cross-check: Dandoloff & Grahovski, exactly solvable thin elastic rod')
    out.append('')
    out.append('python %s, sympy %s, mpmath %s (generated by crosscheck.py)' %
               (platform.python_version(), sp.__version__, mp.__version__))
    out.append('')
    out.append(CONV)
    out.append('| label | local | global | dimension | correct form / note |')
    out.append('|---|---|---|---|---|')
    rd = {r[0]: r for r in ROWS}
    missing = [x for x in ORDER if x not in rd]
    for lab in ORDER + [r[0] for r in ROWS if r[0] not in ORDER]:
        if lab not in rd:
            continue
        _, lo, gl, dm, note = rd[lab]
        out.append('| %s | %s | %s | %s | %s |' % (lab, lo, gl, dm, note.replace('|', '/')))
    if missing:
        out.append('')
        out.append('MISSING ROWS: %s' % missing)
    out.append('')
    out.append(CENTRAL)
    out.append(LEAD)
    out.append('## Evidence (sympy / mpmath output)')
    out.append('')
    for lab, txt in EVID:
        out.append('- **%s**: %s' % (lab, txt.replace('\n', ' ')))
    print('\n'.join(out))


if __name__ == '__main__':
    main()
