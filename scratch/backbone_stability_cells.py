# Cells for book/nonlinear.ipynb: the stability of the backbone curves (issue item 5).
#
# Paste after the backbone section (after cell 18, before the final prose.check cell).  Each "# %%" starts a
# code cell, each "# %% [markdown]" a Markdown cell (its text is the commented block).  The cells use
# `np`, `pp`, `glue`, `new_figure`, `mode_colors`, `cart2` from the chapter's earlier cells, and
# `pendpaper.backbones` (to become `pendpaper.nonlinear.backbones`).
#
# Runtime: 30-50 s on one core (four backbones at 2-degree steps, the band at 0.1-degree steps, two
# branching families to 40 degrees).  Numbers in the prose are glued, for prose.check.

# %% [markdown]
# ## Stability of the backbones: a 2:1 internal resonance
#
# A backbone point is a periodic motion; whether a nearby motion stays near it is decided by its *Floquet
# multipliers*, the eigenvalues of the map that carries a small perturbation once around the orbit
# (the monodromy matrix, from the variational equations integrated with the orbit). Energy conservation and
# the freedom to shift time fix two multipliers at 1, and on the cart the cart's translation and its
# conserved momentum fix two more; the remaining $2(n-1)$ come in reciprocal pairs $\lambda$, $1/\lambda$. The
# motion is stable when they all lie on the unit circle, and unstable when a pair leaves it along the real
# axis: a perturbation then grows by the factor $\lambda$ every period. For the double pendulum on a cart the
# pair describes the second mode riding on the first, $\lambda = e^{\pm 2\pi i\,\Omega/\omega}$ with
# $\Omega/\omega = \omega_2/\omega_1$ = {glue:text}`nl-ratio-linear:.3f` at small amplitude. As the swing grows
# $\Omega/\omega$ reaches 2 (a 2:1 *internal resonance*, so the chapter's premise "without internal
# resonance" fails there): between {glue:text}`nl-band-lo:.2f` and {glue:text}`nl-band-hi:.2f` degrees the pair
# is real ({glue:text}`nl-band-lam:.4f` and its reciprocal at 33 degrees) and the mode-1 motion is unstable,
# if only weakly: a perturbation grows by {glue:text}`nl-band-growth:.1f` % per period. At each edge of the band a new family of periodic
# motions branches off, in which the second mode oscillates at twice the first mode's frequency and the
# half-period symmetry $q(t + T/2) = -q(t)$ of the backbone is lost; a continuation that does not enforce that
# symmetry can jump onto it. The second mode of the cart double pendulum loses stability for good at
# {glue:text}`nl-mode2-edge:.1f` degrees, where its perturbation frequency meets its own (1:1); the
# backbones of the fixed-pivot double pendulum stay stable up to 60 degrees.

# %%
from pendpaper import backbones as bb

fixed2 = pp.Chain.uniform(2, "fixed")
coarse = np.radians(np.arange(0.0, 60.5, 2.0))
band = np.radians(np.arange(31.0, 36.001, 0.1))
stability = {
    ("cart", 1): bb.backbone(cart2, 1, np.union1d(coarse, band)),
    ("cart", 2): bb.backbone(cart2, 2, coarse),
    ("fixed", 1): bb.backbone(fixed2, 1, coarse),
    ("fixed", 2): bb.backbone(fixed2, 2, coarse),
}
linear_of = {"cart": pp.natural_frequencies(cart2)[1:], "fixed": pp.natural_frequencies(fixed2)}
mode1 = stability["cart", 1]
edges = mode1.branch_points
families = {p.family: bb.branching_family(cart2, p, max_amplitude=np.radians(40.0), step=0.04) for p in edges}
at33 = mode1.multipliers[int(np.argmin(abs(np.degrees(mode1.amplitude) - 33.0)))]
glue("nl-ratio-linear", float(linear_of["cart"][1] / linear_of["cart"][0]))
glue("nl-band-lo", float(np.degrees(edges[0].amplitude)))
glue("nl-band-hi", float(np.degrees(edges[1].amplitude)))
glue("nl-band-lam", float(at33[0].real))
glue("nl-band-growth", float(100 * (at33[0].real - 1)))
glue("nl-mode2-edge", float(np.degrees(stability["cart", 2].branch_points[0].amplitude)))

# %%
# NBVAL_CHECK_OUTPUT
expected = {  # (kind, family, degrees) of every multiplier crossing from 0 to 60 degrees
    ("cart", 1): [(1, "odd", 32.55), (1, "brake", 34.26)],
    ("cart", 2): [(1, "brake", 42.36)],
    ("fixed", 1): [],
    ("fixed", 2): [],
}
for key, curve in stability.items():
    got = [(p.kind, p.family, round(float(np.degrees(p.amplitude)), 2)) for p in curve.branch_points]
    if got != expected[key]:
        raise AssertionError(f"{key}: multiplier crossings {got}, expected {expected[key]}")
    crossings = ", ".join(f"{np.degrees(p.amplitude):.2f} deg ({p.family} family)" for p in curve.branch_points)
    bad = np.degrees(curve.amplitude[~curve.stable])
    grid = f"unstable on the grid from {bad.min():.1f} to {bad.max():.1f} deg" if bad.size else "stable on the grid"
    print(f"{key[0]:5s} pivot, mode {key[1]}: pair through +1 at {crossings or 'no amplitude'}; {grid}")
if not (abs(at33[0] - 1.0147) < 5e-4 and abs(at33[1] - 0.9855) < 5e-4 and abs(at33.imag).max() < 1e-9):
    raise AssertionError(f"multipliers at 33 degrees: {at33}")
print(f"cart, mode 1, 33 deg: multipliers {at33[0].real:.4f} and {at33[1].real:.4f} (a real pair: unstable)")
if not (families["odd"].stable[1:].all() and not families["brake"].stable[1:].any()):  # [0] is the branch point
    raise AssertionError("the odd branching family should be stable, the brake family unstable")
print("branching families: 'odd' stable, 'brake' unstable; both exist above their branch point")

# %%
fig, (ax_w, ax_l) = new_figure(width="wide", ncols=2)


def draw(ax, x, y, stable, color, label=None, **kw):
    """Solid where stable, dashed where unstable (the dashed run reaches the neighbouring stable points)."""
    ax.plot(x, np.where(stable, y, np.nan), color=color, label=label, **kw)
    bad = ~np.asarray(stable)
    ax.plot(x, np.where(bad | np.r_[bad[1:], False] | np.r_[False, bad[:-1]], y, np.nan), color=color, ls="--",
            lw=1.6, **kw)


for ((pivot, k), curve), color in zip(stability.items(), mode_colors(4), strict=True):
    draw(ax_w, np.degrees(curve.amplitude), curve.frequency / linear_of[pivot][k - 1], curve.stable, color,
         label=f"{pivot} pivot, mode {k}")
    ax_l.semilogy(np.degrees(curve.amplitude), np.abs(curve.multipliers).max(axis=1), color=color)
ax_w.plot([], [], color="0.3", ls="--", lw=1.6, label="dashed: unstable")
ax_w.set_xlabel("amplitude: largest link angle (degrees)")
ax_w.set_ylabel(r"$\omega(A)\,/\,\omega_{\mathrm{linear}}$")
ax_w.set_title("backbones and their stability")
ax_w.legend(frameon=False, fontsize=7.5, loc="lower left")
# inset: the mode-1 band, with the two branching families (largest link angle over the whole motion)
inset = ax_w.inset_axes([0.55, 0.62, 0.42, 0.33])
deg = np.degrees(mode1.amplitude)
near = (deg > 31) & (deg < 36.5)
draw(inset, deg[near], mode1.frequency[near], mode1.stable[near], mode_colors(4)[0])
for name, fam in families.items():
    keep = np.degrees(fam.amplitude) < 36.5
    inset.plot(np.degrees(fam.amplitude[keep]), fam.frequency[keep], color="0.3" if name == "odd" else "tab:purple",
               ls=":" if name == "odd" else "--", lw=1.0,
               label=f"{name} family ({'stable' if name == 'odd' else 'unstable'})")
inset.set_xlim(31, 36.5)
inset.tick_params(labelsize=6)
inset.legend(frameon=False, fontsize=5.5, loc="lower left")
inset.set_title("cart, mode 1: the 2:1 band (rad/s)", fontsize=6.5)
ax_l.axhline(1.0, color="0.6", lw=0.6)
ax_l.set_xlabel("amplitude: largest link angle (degrees)")
ax_l.set_ylabel(r"largest Floquet multiplier $|\lambda|$")
ax_l.set_title("growth of a perturbation per period")
# inset: the real pair in the band, lambda and 1/lambda
inset_l = ax_l.inset_axes([0.08, 0.55, 0.45, 0.4])
for j in range(2):
    inset_l.plot(deg[near], np.abs(mode1.multipliers[near, j]), color=mode_colors(4)[0])
inset_l.axvspan(np.degrees(edges[0].amplitude), np.degrees(edges[1].amplitude), color="0.5", alpha=0.2, lw=0)
inset_l.tick_params(labelsize=6)
inset_l.set_title(r"cart, mode 1: $|\lambda|$, $|1/\lambda|$", fontsize=6.5)
fig

# %%
# the bifurcation diagram: the symmetry-breaking part of the motion against amplitude
fig, (ax_b,) = new_figure()
wide = (deg > 31) & (deg < 40.5)
draw(ax_b, deg[wide], np.zeros(wide.sum()), mode1.stable[wide], mode_colors(4)[0], label="backbone (symmetric)")
for name, fam in families.items():
    for sign in (1, -1):  # the family and its mirror image -q(t + T/2)
        draw(ax_b, np.degrees(fam.amplitude), sign * np.degrees(fam.asymmetry), np.r_[fam.stable[1], fam.stable[1:]],
             "0.3" if name == "odd" else "tab:purple", label=f"{name} family" if sign == 1 else None)
ax_b.set_xlim(31, 40)
ax_b.set_xlabel("amplitude: largest link angle over the motion (degrees)")
ax_b.set_ylabel(r"$\max |q(t) + q(t + T/2)|\,/\,2$ (degrees)")
ax_b.set_title("cart double pendulum, mode 1: the branching families")
ax_b.legend(frameon=False, fontsize=7.5, loc="upper left")
fig
