# Cells for book/isolation.ipynb: the tilting pivot as an input (review item 6) and the exact
# low-frequency limit of the inertial sensor (item 4b).  Percent format: each "# %%" starts a cell.
#
# Where they go
# -------------
# 1. Cell 7 (markdown, "## Where the damping sits matters"): replace the sentence
#        "Far below them $1 - H \approx (\omega/\omega_1)^2$ up to a constant: the sensor measures
#        acceleration."
#    by the text of CELL 7 REPLACEMENT below (it uses the glue key iso-c-3, glued in CELL 8 ADDITION).
# 2. Cell 8 (code, the damping figure): insert the lines of CELL 8 ADDITION after its first line,
#    `chain3 = chains[3]`, or paste them as a code cell of their own just after cell 8.
# 3. After cell 8 (before "## The translating pivot: a force on the cart"), insert the cells
#    TILT-1 ... TILT-5 in order.  TILT-2 carries figure metadata (given in its first comment).
# 4. Cell 1 (imports): replace the pendpaper.response import line by CELL 1 ADDITION.
# 5. book/api.md, "## Forced response": add `.. automodule:: pendpaper.tilt_response`.
# The last cell of the chapter (prose.check) then guards every number these cells glue.
#
# scratch/run_isolation_tilt_cells.py runs these cells after the chapter's cells 1 and 8 (their context:
# np, pp, new_figure, glue, LOSS, chain3) and writes the figure to scratch/isolation_tilt.png.

# %%
# CELL 1 ADDITION (code): in the chapter's imports (cell 1), these lines replace the line
# `from pendpaper.response import Structural, ViscousLinks, cart_force_response, ...`
from pendpaper.response import (
    Structural,
    ViscousLinks,
    acceleration_sensitivity,
    cart_force_response,
    ground_transmissibility,
    loglog_slope,
)
from pendpaper.tilt_response import (
    simulated_tilt_response,
    tilt_apparent_acceleration,
    tilt_sensor_reading,
    tilt_transmissibility,
)

# %% [markdown]
# CELL 7 REPLACEMENT (markdown; replaces one sentence of cell 7)
#
# Far below them the chain hangs in the frame as in a steady gravity field tipped by the frame's
# acceleration $a_0 = -\omega^2 x_0$. Every link carries the horizontal load $-T_j a_0$ across its tension
# $g T_j$, so every link leans by the same angle $-a_0/g$ whatever the masses. Hence, exactly to leading
# order and for any chain on a fixed pivot, $1 - H = -\omega^2 L/g + O(\omega^4)$ with $L$ the chain's
# total length: the sensor reads $x_0 - x_n = (L/g)\,a_0$ and measures acceleration, with the sensitivity
# $L/g$ ({func}`~pendpaper.response.acceleration_sensitivity`; {glue:text}`iso-c-3:.4f` s² for the
# 3-stage chain of 1 m).

# %%
# CELL 8 ADDITION (code): the number CELL 7 REPLACEMENT shows, and the check behind it
c3 = acceleration_sensitivity(chain3)
if not np.isclose(c3, chain3.total_length / chain3.g, rtol=1e-13):
    raise AssertionError(f"acceleration sensitivity {c3!r} is not L/g = {chain3.total_length / chain3.g!r}")
glue("iso-c-3", c3)

# %% [markdown]
# TILT-1 (markdown)
#
# ## The tilting pivot as an input
#
# The paper's stated application is inertial sensing free of the coupling between tilt and horizontal
# motion. So the platform's tilt $\alpha(t)$ is an input in its own right. The platform turns about the
# point of suspension, which does not move, and acts on the chain only through the first hinge spring,
# $k_{r1}(\theta_1 - \alpha)^2/2$. The damping model acts on that spring as on every other, that is on the
# relative angle $\theta_1 - \alpha$. In horizontal positions the tilt is then a force
# $s(\omega)\,k_{r1}\alpha/l_1$ on the top bob alone, and the **tilt transmissibility**
# {func}`~pendpaper.tilt_response.tilt_transmissibility` is $x_n/\alpha$, in metres per radian. Here $x_n$
# is the bob's horizontal position in the laboratory, measured from the pivot.
#
# A displacement sensor fixed to the platform measures something else. It reads the bob's position along
# the platform's own horizontal axis, $(\cos\alpha, \sin\alpha)$, relative to the point of the platform
# where the bob hangs at rest. That point lies on the platform's "down" axis, at the depth
# $\Lambda_n = l_1 + \dots + l_n$, so the reading is exactly $r_n = x_n\cos\alpha + y_n\sin\alpha$, and to
# first order $r_n = x_n - \Lambda_n\alpha$ ({func}`~pendpaper.tilt_response.tilt_sensor_reading`). With
# the platform level and translated by $x_0$, the same sensor reads $x_n - x_0$.
#
# Both limits are exact. Far below the resonances the chain follows the tilted equilibrium. In the angles
# this is a ladder: each link is tied to the vertical by gravity, $g l_j T_j$, and to its neighbours by the
# hinges. So $\theta_j = \alpha\,\rho_1\cdots\rho_j$, with $\rho_n = k_{rn}/(k_{rn} + g l_n T_n)$ and
# $\rho_j = k_{rj}/(k_{rj} + g l_j T_j + k_{r,j+1}(1 - \rho_{j+1}))$ from the bottom up. The static tilt of
# the bob, $x_n/\alpha = \sum_j l_j\rho_1\cdots\rho_j$, lies between 0 (no first hinge: the chain hangs
# plumb) and $\Lambda_n$ (rigid hinges: the chain tilts with the platform). What is left, $1 - \theta_j/\alpha$,
# is the lean of the same chain in a frame accelerating at $g$. So the sensor's static reading is
# $r_n/\alpha = -g\,c_n$, where $c_n$ is its sensitivity to acceleration: **a slow tilt $\alpha$ reads
# exactly as a horizontal acceleration $g\alpha$**, whatever the masses, lengths and hinges. Far above the
# resonances the bob stays put and the platform turns beneath it, so $r_n/\alpha \to -\Lambda_n$.

# %%
# TILT-2 (code). Cell metadata:
# {"mystnb": {"figure": {"name": "isolation-fig-tilt", "caption": "The paper's baseline triple pendulum on
#  a tilting platform (1 kg, 1 m, hinges k_r = 1 and 30 N m/rad), structural damping eta = 0.001. Left:
#  ground transmissibility, platform held level. Middle: bottom bob per radian of tilt, in the laboratory
#  (solid) and as the platform's sensor reads it (dashed); dotted: the rigid lever arm L. Right: the
#  ground acceleration that the sensor cannot tell from one radian of tilt; dotted: g, the low-frequency
#  tilt-horizontal coupling, and L omega^2."}}}
HINGES = {1.0: "C0", 30.0: "C3"}  # N m/rad: the paper's baseline, and hinges as stiff as gravity's m g l
tilted = {k: pp.Chain.uniform(3, "tilt", stiffness=k) for k in HINGES}
w_tilt = np.geomspace(0.05, 200.0, 2000)
length, gravity = tilted[1.0].total_length, tilted[1.0].g

fig, axes = new_figure("wide", ncols=3, aspect=1.1)
for z, (k, chain) in enumerate(tilted.items()):
    color, label, on_top = HINGES[k], rf"$k_r$ = {k:g} N m/rad", {"zorder": 3 - z}
    axes[0].loglog(w_tilt, np.abs(ground_transmissibility(chain, w_tilt, LOSS)), color=color, label=label, **on_top)
    axes[1].loglog(w_tilt, np.abs(tilt_transmissibility(chain, w_tilt, LOSS)), color=color, label=label, **on_top)
    axes[1].loglog(w_tilt, np.abs(tilt_sensor_reading(chain, w_tilt, LOSS)), color=color, ls="--", lw=1.2)
    axes[2].loglog(w_tilt, np.abs(tilt_apparent_acceleration(chain, w_tilt, LOSS)), color=color, lw=1.3, **on_top)
axes[1].axhline(length, color="0.4", ls=":", lw=1)
axes[1].text(0.06, 6.0, r"rigid tilt, $L$", fontsize=8, color="0.3")
axes[1].plot([], [], color="0.3", ls="--", lw=1.2, label=r"platform sensor $r_3$")
axes[2].axhline(gravity, color="0.4", ls=":", lw=1)
axes[2].text(0.06, 1.6 * gravity, r"$g$", fontsize=9, color="0.3")
axes[2].loglog(w_tilt, length * w_tilt**2, color="0.4", ls=":", lw=1)
axes[2].text(45.0, length * 45.0**2 / 12, r"$L\omega^2$", fontsize=8, color="0.3")
axes[0].set(ylabel=r"$|x_3/x_0|$", title="ground translation", ylim=(1e-9, 3e3))
axes[1].set(ylabel=r"$|x_3/\alpha|$, $|r_3/\alpha|$ (m/rad)", title="platform tilt", ylim=(1e-8, 3e3))
axes[2].set(ylabel=r"$|a/\alpha|$ (m s$^{-2}$ per rad)", title="tilt as acceleration", ylim=(1e-1, 1e6))
for ax in axes:
    ax.set_xlabel(r"$\omega$ (rad/s)")
axes[0].legend(frameon=False, loc="lower left", fontsize=8)
axes[1].legend(frameon=False, loc="lower left", fontsize=8)
fig

# %%
# TILT-3 (code)
# NBVAL_CHECK_OUTPUT
# The tilt transmissibility against the nonlinear, undamped equations of motion driven by
# alpha(t) = ALPHA0 sin(omega t), from the linear steady state; amplitude and phase fitted over 10 periods.
# The equations are odd in the angles and the tilt, so the two agree to O(ALPHA0^2) = 1e-8: the table prints
# 7 significant digits and the errors against a bound of ALPHA0^2.
ALPHA0 = 1e-4
baseline = tilted[1.0]
w_n = pp.natural_frequencies(baseline)
drives = np.array([0.5 * w_n[0], np.sqrt(w_n[0] * w_n[1]), np.sqrt(w_n[1] * w_n[2]), 2.0 * w_n[2]])
x_sim, r_sim = simulated_tilt_response(baseline, drives, amplitude=ALPHA0, periods=10)
x_lin = tilt_transmissibility(baseline, drives, Structural(0.0))
r_lin = tilt_sensor_reading(baseline, drives, Structural(0.0))
print(f"{'omega (rad/s)':>13} {'x3/alpha linear':>16} {'r3/alpha linear':>16}  errors below {ALPHA0**2:.0e}")
worst = 0.0
for w, xs, xl, rs, rl in zip(drives, x_sim, x_lin, r_sim, r_lin, strict=True):
    errors = [abs(abs(xs / xl) - 1), abs(np.angle(xs / xl)), abs(abs(rs / rl) - 1), abs(np.angle(rs / rl))]
    worst = max(worst, *errors)
    ok = "yes" if max(errors) < ALPHA0**2 else "NO"
    print(f"{w:13.4f} {xl.real:+16.7g} {rl.real:+16.7g}  {ok}")
if worst >= ALPHA0**2:
    raise AssertionError(f"simulation and linear tilt response differ by {worst:.2e} (bound {ALPHA0**2:.0e})")

# %%
# TILT-4 (code): the numbers TILT-5 shows
base_c = acceleration_sensitivity(baseline)
if not np.isclose(-tilt_sensor_reading(baseline, 0.0, LOSS)[0], baseline.g * base_c, rtol=1e-12):
    raise AssertionError("a slow tilt must read as the acceleration g alpha")
glue("iso-tilt-static-1", float(tilt_transmissibility(baseline, 0.0, LOSS)[0].real))
glue("iso-tilt-static-30", float(tilt_transmissibility(tilted[30.0], 0.0, LOSS)[0].real))
glue("iso-tilt-reading-1", float(-tilt_sensor_reading(baseline, 0.0, LOSS)[0].real))
glue("iso-tilt-c-1", base_c)
glue("iso-tilt-lg", baseline.total_length / baseline.g)
glue("iso-tilt-worst", worst, bound=(0.0, ALPHA0**2))
ten = 2 * np.pi * 10.0  # 10 Hz
glue("iso-tilt-a10", float(np.abs(tilt_apparent_acceleration(baseline, ten, LOSS))[0]))

# %% [markdown]
# TILT-5 (markdown)
#
# {numref}`isolation-fig-tilt` puts the tilt beside the ground translation for the paper's baseline triple
# pendulum on a tilting platform. The paper's hinges ($k_r$ = 1 N m/rad) are weak against gravity, whose
# stiffness on link $j$ is $g l_j T_j \geq m g l$, so a slow tilt of one radian moves the bottom bob by only
# {glue:text}`iso-tilt-static-1:.4f` m. With $k_r$ = 30 N m/rad it moves by {glue:text}`iso-tilt-static-30:.3f`
# m, against $L$ = 3 m for a chain that tilted rigidly with the platform. Above the resonances the hinges
# cost isolation. A hinge joins a bob to the bob two stages up, so both inputs skip stages: through three
# stages with hinges, $|x_3/x_0|$ and $|x_3/\alpha|$ both fall only as $\omega^{-4}$, not as the
# $\omega^{-6}$ of the chains without hinges in {numref}`isolation-fig-stages`.
#
# The platform's own sensor tells another story (dashed lines). It reads $r_3/\alpha$ =
# −{glue:text}`iso-tilt-reading-1:.4f` m/rad at low frequency, which is $-g c_3$ with $c_3$ =
# {glue:text}`iso-tilt-c-1:.4f` s² its acceleration sensitivity (just below the $L/g$ =
# {glue:text}`iso-tilt-lg:.4f` s² of a chain without hinges). At high frequency it reads the lever arm $L$
# of the frame turning beneath a bob at rest. Read as an accelerometer (right), the sensor turns one radian
# of slow tilt into exactly $g$ of apparent horizontal acceleration, for either hinge stiffness, and for any
# chain. This is the equivalence principle: a tilted frame cannot tell the sideways component of gravity
# from an acceleration. No choice of masses, lengths or hinges removes this coupling below the resonances,
# so a pendulum sensor that is to be immune to tilt needs the tilt measured separately and subtracted, and
# tilt noise $\alpha(\omega)$ limits its low-frequency acceleration floor to $g\,\alpha(\omega)$. At 10 Hz the
# coupling is {glue:text}`iso-tilt-a10:.0f` m/s² per radian, the $L\omega^2$ of the lever arm: there the
# sensor reads displacement, and a tilt reads as the displacement $L\alpha$.
#
# The table checks the transfer functions against the full nonlinear equations of motion
# ({mod}`pendpaper.simulate`), driven by $\alpha(t) = 10^{-4}\sin\omega t$ with no damping, at four
# frequencies between and around the resonances. The amplitudes and phases agree to within
# {glue:text}`iso-tilt-worst:.0e` (bounded by $\alpha_0^2 = 10^{-8}$, the size of the nonlinear terms).
