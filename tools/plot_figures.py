#!/usr/bin/env python3
"""Draws one figure of `cubemono figures` from the data files in its folder.

Usage: plot_figures.py DIR   (DIR holds figure.json and the data it lists; writes DIR/<name>.png
and DIR/<name>.pdf). cubemono computes everything; this script only reads the files and draws:
the unfolding of the cube below is a drawing convention, not a computation of the model.
"""
import csv
import json
import math
import os
import sys
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.backends.backend_pdf import PdfPages  # noqa: E402
from matplotlib.colors import hsv_to_rgb  # noqa: E402

plt.rcParams.update({"font.size": 9, "axes.titlesize": 9, "legend.fontsize": 7, "savefig.dpi": 150})

# One marker shape and one colour per irrep, every shape different (so that no pair is told apart
# by colour alone), colours from the Okabe-Ito palette (distinguishable with the common colour-vision
# deficiencies).
IRREP_STYLE = {
    "A1": ("o", "#0072B2"), "A2": ("s", "#E69F00"), "E": ("D", "#009E73"), "T1": ("^", "#D55E00"),
    "T2": ("v", "#CC79A7"), "G1": ("p", "#56B4E9"), "G2": ("h", "#000000"), "H": ("*", "#8C6D31"),
}
IRREP_TEX = {"A1": "$A_1$", "A2": "$A_2$", "E": "$E$", "T1": "$T_1$", "T2": "$T_2$", "G1": "$G_1$", "G2": "$G_2$", "H": "$H$"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def irrep_of(label):
    """The irrep of a single-irrep label ("T1", "2H" -> "H"); None for compound or unresolved labels."""
    if label is None or "+" in label or label == "unresolved":
        return None
    return label.lstrip("0123456789")


def save(fig, folder, name):
    fig.savefig(os.path.join(folder, name + ".png"), bbox_inches="tight")
    fig.savefig(os.path.join(folder, name + ".pdf"), bbox_inches="tight")
    plt.close(fig)


# ---- the cube's surface, unfolded into a cross, and in 3D ----------------------------------------

# Each face: (axis, sign) of its outward normal and the map of a surface point to the plane of the
# cross (front y = -1/2 in the middle, top above it, bottom below, left and right beside it, back at
# the far right), so that faces sharing an edge in the cross share it on the cube.
NET = {
    ("y", -1): lambda x, y, z: (x, z),
    ("z", +1): lambda x, y, z: (x, 1 + y),
    ("z", -1): lambda x, y, z: (x, -1 - y),
    ("x", +1): lambda x, y, z: (1 + y, z),
    ("y", +1): lambda x, y, z: (2 - x, z),
    ("x", -1): lambda x, y, z: (-1 - y, z),
}


def read_sites(path):
    rows = read_csv(path)
    return np.array([[float(Fraction(r[k])) for k in ("x", "y", "z")] for r in rows])


def on_face(p, axis, sign):
    return abs(p["xyz".index(axis)] - sign * 0.5) < 1e-9


def faces_of(points):
    """For each face, the indices of the sites on it."""
    return {face: [i for i, p in enumerate(points) if on_face(p, *face)] for face in NET}


def net_raster(points, values, nd):
    """The values on the cross: an image of (3 n + 1) x (4 n + 1) pixels, NaN outside the net."""
    n = nd - 1
    shape = (3 * n + 1, 4 * n + 1) + np.shape(values)[1:]
    image = np.full(shape, np.nan, dtype=np.result_type(values, float))
    for face, members in faces_of(points).items():
        for i in members:
            u, v = NET[face](*points[i])
            col, row = int(round((u + 1.5) * n)), int(round((v + 1.5) * n))
            image[row, col] = values[i]
    return image


# The faces seen from the 3D view below (azimuth -60, elevation 25): mplot3d orders polygons
# within one surface only, so the hidden faces are left out rather than drawn over the seen ones.
VISIBLE = (("x", +1), ("y", -1), ("z", +1))


def draw_cube_3d(ax, points, density, nd, cmap="gray_r", vmax=None):
    """|psi|^2 on the closed cube, seen from outside: each visible face a surface coloured by the
    mean of its cells' four corners (darker = larger), on the scale 0..vmax (default: its maximum)."""
    vmax = vmax or float(np.max(density)) or 1.0
    colormap = plt.get_cmap(cmap)
    coords = np.round((points + 0.5) * (nd - 1)).astype(int)
    for face, members in faces_of(points).items():
        if face not in VISIBLE:
            continue
        axis = "xyz".index(face[0])
        others = [a for a in range(3) if a != axis]
        grid = np.zeros((nd, nd))
        X, Y, Z = (np.zeros((nd, nd)) for _ in range(3))
        for i in members:
            a, b = coords[i][others[0]], coords[i][others[1]]
            grid[a, b] = density[i]
            X[a, b], Y[a, b], Z[a, b] = points[i]
        cells = (grid[:-1, :-1] + grid[1:, :-1] + grid[:-1, 1:] + grid[1:, 1:]) / 4
        ax.plot_surface(X, Y, Z, facecolors=colormap(cells / vmax), shade=False, linewidth=0, antialiased=False)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=-60)
    ax.set_axis_off()


def domain_colour(psi):
    """hue = arg psi from -pi to pi, brightness from |psi| (relative to its maximum)."""
    amp = np.abs(psi)
    top = np.nanmax(amp) or 1.0
    hue = (np.angle(psi) + np.pi) / (2 * np.pi)
    hsv = np.stack([np.nan_to_num(hue), np.ones_like(amp), np.nan_to_num(np.sqrt(amp / top))], axis=-1)
    rgb = hsv_to_rgb(hsv)
    alpha = np.where(np.isnan(amp), 0.0, 1.0)
    return np.concatenate([rgb, alpha[..., None]], axis=-1)


# ---- the figures -------------------------------------------------------------------------------

def signed_pi_fraction(text):
    """theta/pi in [0, 2) as the equivalent value in (-1, 1], exactly (for the labels)."""
    t = Fraction(text)
    return t - 2 if t > 1 else t


FACE_NAMES = (("front\n$y=-1/2$", ("y", -1)), ("top\n$z=+1/2$", ("z", 1)), ("bottom\n$z=-1/2$", ("z", -1)),
              ("right\n$x=+1/2$", ("x", 1)), ("back\n$y=+1/2$", ("y", 1)), ("left\n$x=-1/2$", ("x", -1)))


def phase_colormap():
    """PuOr (orange-purple, readable with the common colour-vision deficiencies) with a mid-grey
    centre, so that a link of phase 0 is drawn visibly rather than white on white."""
    from matplotlib.colors import LinearSegmentedColormap
    base = plt.get_cmap("PuOr")
    return LinearSegmentedColormap.from_list("PuOr_grey", [base(0.0), base(0.25), (0.55, 0.55, 0.55), base(0.75), base(1.0)])


def face_key(ax, anchor, size):
    """A small key of the unfolded cross with the face names, in an empty corner of the net."""
    u0, v0 = anchor
    for name, face in FACE_NAMES:
        cu, cv = NET[face](*(0.5 * np.array([1 if a == face[0] else 0 for a in "xyz"]) * face[1]))
        ax.add_patch(plt.Rectangle((u0 + size * (cu - 0.5), v0 + size * (cv - 0.5)), size, size, facecolor="white",
                                   edgecolor="0.3", linewidth=0.6, zorder=1))
        ax.text(u0 + size * cu, v0 + size * cv, name, ha="center", va="center", fontsize=5.2, color="0.2", zorder=2)


def link_variables(folder, fig_json):
    points = read_sites(os.path.join(folder, "sites.csv"))
    links = read_csv(os.path.join(folder, "links.csv"))
    nd = fig_json["parameters"]["Nd"]
    M = fig_json["parameters"]["M"]
    fig, ax = plt.subplots(figsize=(7.2, 5.6))
    ordinary = [abs(float(signed_pi_fraction(l["theta_over_pi"]))) for l in links if l["seam"] == "0"]
    scale = max(ordinary) if ordinary and max(ordinary) > 0 else 1.0
    cmap = phase_colormap()
    norm = plt.Normalize(-scale, scale)
    for face, f in NET.items():
        corners = [f(*p) for p in points if on_face(p, *face)]
        us, vs = zip(*corners)
        ax.add_patch(plt.Rectangle((min(us), min(vs)), max(us) - min(us), max(vs) - min(vs), fill=True,
                                   facecolor="#f6f6f6", edgecolor="0.3", linewidth=0.8, zorder=0))
    for link in links:
        a, b = int(link["from"]), int(link["to"])
        theta = signed_pi_fraction(link["theta_over_pi"])
        seam = link["seam"] == "1"
        for face, f in NET.items():
            if not (on_face(points[a], *face) and on_face(points[b], *face)):
                continue
            (u0, v0), (u1, v1) = f(*points[a]), f(*points[b])
            colour = "#d62728" if seam else cmap(norm(float(theta)))
            ax.annotate("", xy=(u1, v1), xytext=(u0, v0),
                        arrowprops=dict(arrowstyle="<|-|>" if seam else "-|>", color=colour,
                                        lw=2.2 if seam else 1.6, shrinkA=3, shrinkB=3))
            # The label beside its link (above a horizontal one, right of a vertical one), so the arrow shows.
            horizontal = abs(v1 - v0) < abs(u1 - u0)
            ax.text((u0 + u1) / 2 + (0 if horizontal else 0.025), (v0 + v1) / 2 + (0.035 if horizontal else 0), str(theta),
                    fontsize=6, ha="center" if horizontal else "left", va="bottom" if horizontal else "center",
                    color="#8b0000" if seam else "k", bbox=dict(boxstyle="round,pad=0.04", fc="white", ec="none", alpha=0.8))
    face_key(ax, (1.62, 1.14), 0.31)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
    bar = fig.colorbar(sm, ax=ax, shrink=0.55, pad=0.01)
    bar.set_label(r"link phase $\theta_{ij}/\pi$ (colour scale $\pm$%s; the labels are exact)" % str(Fraction(scale).limit_denominator(10**6)),
                  fontsize=7.5)
    bar.ax.tick_params(labelsize=7)
    ax.plot([], [], color="#d62728", lw=2.2, label="links across the cut $z = 0$:\nWu-Yang factor $\\Lambda(s) = 3Bs/2$")
    ax.legend(loc="center", bbox_to_anchor=(1.55, -1.05), bbox_transform=ax.transData, fontsize=7, frameon=False)
    ax.set_xlim(-1.6, 2.6)
    ax.set_ylim(-1.6, 1.6)
    ax.set_aspect("equal")
    phi = fig_json["numbers"]["flux_per_plaquette"].replace("pi", r"\pi")
    ax.set_title(f"Link variables on the unfolded cube, $N_d = {nd}$, $M = {M}$ ($B = M\\pi/3$ per face):\n"
                 f"every plaquette carries $\\phi = B/{(nd - 1) ** 2} = {phi}$; an arrow points along $i \\to j$, "
                 r"the direction in which $\theta_{ij}$ is accumulated", fontsize=8)
    ax.set_axis_off()
    save(fig, folder, "link_variables")


def dodged(xs, ys, close, step=0.16):
    """x offsets that spread points of one x whose y lie within `close` of each other (degenerate
    or near-degenerate manifolds), symmetrically about x, so that no marker hides another."""
    out = list(xs)
    by_x = {}
    for i, x in enumerate(xs):
        by_x.setdefault(x, []).append(i)
    for members in by_x.values():
        members.sort(key=lambda i: ys[i])
        group = [members[0]]
        for i in members[1:] + [None]:
            if i is not None and ys[i] - ys[group[-1]] <= close:
                group.append(i)
                continue
            for k, j in enumerate(group):
                out[j] = xs[j] + step * (k - (len(group) - 1) / 2)
            group = [i] if i is not None else []
    return out


def scatter_by_irrep(ax, xs, ys, labels, size=18, dodge=None, legend_outside=False):
    seen = set()
    if dodge:
        xs = dodged(xs, ys, dodge)
    for x, y, label in zip(xs, ys, labels):
        irrep = irrep_of(label)
        marker, colour = IRREP_STYLE.get(irrep, ("x", "k"))
        name = IRREP_TEX.get(irrep, irrep) if irrep else "compound / unresolved"
        ax.scatter([x], [y], marker=marker, color=colour, s=size, label=None if name in seen else name,
                   edgecolors="none" if marker != "x" else None, zorder=3)
        seen.add(name)
    order = [IRREP_TEX[k] for k in IRREP_STYLE] + ["compound / unresolved"]
    handles, names = ax.get_legend_handles_labels()
    pairs = sorted(zip(handles, names), key=lambda p: order.index(p[1]) if p[1] in order else 99)
    if legend_outside:
        ax.legend([h for h, _ in pairs], [n for _, n in pairs], loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    else:
        ax.legend([h for h, _ in pairs], [n for _, n in pairs], loc="best", ncol=2)


def low_energy_irreps(folder, fig_json):
    rows = read_csv(os.path.join(folder, "manifolds.csv"))
    p = fig_json["parameters"]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ms = [int(r["M"]) for r in rows]
    es = [float(r["energy"]) for r in rows]
    top = max(es)
    scatter_by_irrep(ax, ms, es, [r["label"] for r in rows], 34, dodge=0.012 * top, legend_outside=True)
    grid = np.linspace(min(ms) - 0.4, max(ms) + 0.4, 2)
    ax.plot(grid, np.pi * grid / 3, color="0.6", lw=0.8, ls="--", zorder=1, label="_")
    ax.text(max(ms) + 0.35, np.pi * (max(ms) + 0.35) / 3 - 0.03 * top, r"$E = B = \pi M/3$", fontsize=7, color="0.4", ha="right", va="top")
    ax.set_xticks(range(min(ms), max(ms) + 1))
    ax.set_xlabel(r"monopole number $M$ (flux $B = M\pi/3$ per face)")
    ax.set_ylabel(r"energy $E$ (units of $\hbar^2/2m a^2$, $a$ the cube edge)")
    ax.set_title(f"The {p['manifolds']} lowest manifolds at $N_d = {p['Nd']}$: irreps of $O$ (even $M$) and $2O$ (odd $M$)\n"
                 "(markers of nearly degenerate manifolds set side by side)", fontsize=8.5)
    save(fig, folder, "low_energy_irreps")


def landau_levels(folder, fig_json):
    rows = read_csv(os.path.join(folder, "spectrum.csv"))
    counts = read_csv(os.path.join(folder, "counts.csv"))
    p = fig_json["parameters"]
    fig = plt.figure(figsize=(7.0, 7.4))
    grid = fig.add_gridspec(2, 2, height_ratios=[3, 1.25], width_ratios=[1.55, 1], hspace=0.28, wspace=0.42)
    ax, zx, bx = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, :])
    band = [r.get("band", "") for r in rows]
    Ms, Es = np.array([int(r["M"]) for r in rows]), np.array([float(r["energy"]) for r in rows])
    gap = np.array([b == "gap" for b in band])
    lines = np.linspace(0, p["Mmax"], 200)
    colours = ("#0072B2", "#E69F00", "#009E73")
    for n, colour in enumerate(colours):  # thin, behind the levels, so that the broadening shows
        ax.plot(lines, math.pi / 3 * (2 * n + 1) * lines, "-", color=colour, lw=0.7, alpha=0.7, zorder=1,
                label=f"$E_{n} = {2 * n + 1 if n else ''}\\pi M/3$")
    ax.scatter(Ms[~gap], Es[~gap], s=30, color="k", marker="_", lw=0.6, zorder=2)
    ax.scatter(Ms[gap], Es[gap], s=34, color="#D55E00", marker="_", lw=1.4, zorder=3,
               label="between $n = 1$ and $n = 2$: the corner octet")
    ax.set_ylim(0, p["energy_max"])
    ax.set_xlabel("monopole number $M$")
    ax.set_ylabel(r"energy $E$ ($\hbar^2/2ma^2$)")
    ax.legend(loc="upper left", fontsize=6.5, framealpha=0.9)
    ax.set_title(f"Spectrum for $M \\leq {p['Mmax']}$ at $N_d = {p['Nd']}$ with the continuum Landau levels", fontsize=8.5)
    # The broadening, drawn where the lines hide it: the lowest level's states over B = pi M / 3.
    lll = np.array([b == "lll" for b in band]) & (Ms > 0)
    zx.scatter(Ms[lll], Es[lll] / (math.pi * Ms[lll] / 3), s=22, color="k", marker="_", lw=0.8)
    zx.axhline(1.0, color=colours[0], lw=0.7)
    zx.set_xlabel("monopole number $M$")
    zx.set_ylabel(r"$E / B$ in the lowest level ($B = \pi M/3$)")
    zx.set_title("the lowest level's broadening", fontsize=8.5)
    M = [int(c["M"]) for c in counts]
    bx.plot(M, [int(c["expected"]) for c in counts], "-", color=colours[0], lw=0.8, label="$M + 1$")
    bx.plot(M, [int(c["lll_states"]) for c in counts], "o", ms=3.5, color=colours[0], label="states in the broadened lowest level")
    bx.plot(M, [int(c["between_n1_n2"]) for c in counts], "s", ms=3.5, color="#D55E00", label="states between $n = 1$ and $n = 2$")
    bx.axhline(8, color="#D55E00", lw=0.6, ls=":", label="eight: the corner octet")
    bx.set_xlabel("monopole number $M$")
    bx.set_ylabel("number of states")
    bx.legend(loc="upper left", fontsize=6.5, frameon=False)
    save(fig, folder, "landau_levels")


def lll_splitting(folder, fig_json):
    rows = read_csv(os.path.join(folder, "lll.csv"))
    cont = read_csv(os.path.join(folder, "continuum.csv"))
    p = fig_json["parameters"]
    fig, (ax, bx, cx) = plt.subplots(1, 3, figsize=(13, 4.2))
    scatter_by_irrep(ax, [int(r["M"]) for r in rows], [float(r["minus_B"]) for r in rows], [r["label"] for r in rows], 30)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("monopole number $M$")
    ax.set_ylabel(r"$E - \pi M/3$")
    ax.set_title(f"(a) $N_d = {p['Nd']}$")
    scatter_by_irrep(bx, [int(r["M"]) for r in rows], [float(r["minus_mean"]) for r in rows], [r["label"] for r in rows], 30)
    bx.axhline(0, color="0.5", lw=0.6)
    bx.set_xlabel("monopole number $M$")
    bx.set_ylabel(r"$E - \bar E_{\rm LLL}$")
    bx.set_title(f"(b) $N_d = {p['Nd']}$, relative to the level's mean")
    # (c) the continuum limit: each LLL manifold's extrapolated E - pi M/3 with its error bar.
    for c in cont:
        irrep = irrep_of(c["label"])
        marker, colour = IRREP_STYLE.get(irrep, ("x", "k"))
        offset = 0.1 * (list(IRREP_STYLE).index(irrep) - 3.5) if irrep in IRREP_STYLE else 0
        cx.errorbar([int(c["M"]) + offset], [1e6 * float(c["continuum_minus_B"])], yerr=[1e6 * float(c["error"])],
                    fmt=marker, color=colour, ms=4, capsize=2, lw=0.8)
    cx.axhline(0, color="0.5", lw=0.6)
    cx.set_xlabel("monopole number $M$")
    cx.set_ylabel(r"continuum $E - \pi M/3$  $(\times 10^{-6})$")
    cx.set_title(r"(c) extrapolated to $h \to 0$, with error bars (estimates)")
    fig.suptitle(r"Splitting of the lowest Landau level by the cube: at finite $N_d$ (a, b), and in the continuum (c); $E$ in $\hbar^2/2ma^2$", y=1.02)
    fig.tight_layout()
    save(fig, folder, "lll_splitting")


def butterfly_points(path):
    rows = read_csv(path)
    return np.array([float(r["flux"]) for r in rows]), np.array([float(r["energy"]) for r in rows]), rows


CUBE_COLOUR, TORUS_COLOUR = "#E69F00", "#0072B2"  # orange and blue: told apart with any common colour-vision deficiency


def cube_vs_torus(folder, fig_json):
    p = fig_json["parameters"]
    cf, ce, _ = butterfly_points(os.path.join(folder, "cube.csv"))
    tf, te, _ = butterfly_points(os.path.join(folder, "torus.csv"))
    marked = read_csv(os.path.join(folder, "marked.csv"))
    mf, me = np.array([float(r["flux"]) for r in marked]), np.array([float(r["energy"]) for r in marked])
    fig = plt.figure(figsize=(7.2, 7.6))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 1.25], hspace=0.32, wspace=0.25)
    top = p["window"] / p["period"]
    for k, (f, e, colour, name) in enumerate(((tf, te, TORUS_COLOUR, f"torus ${p['torus'][0]}\\times{p['torus'][1]}$"),
                                               (cf, ce, CUBE_COLOUR, f"cube, $N_d = {p['Nd']}$"))):
        ax = fig.add_subplot(grid[0, k])
        ax.scatter(f, e, s=0.15, color=colour, lw=0, rasterized=True)
        for x0 in (0, 1 - top):
            ax.add_patch(plt.Rectangle((x0, -4.1), top, 8.2, fill=False, ec="k", lw=0.8))
        ax.set_xlabel(r"flux per plaquette $\phi/2\pi$")
        ax.set_ylabel("energy $E$ (units of the hopping)")
        ax.set_title(name + " (pure hopping $-A_U$)", fontsize=8.5)
    # Both boxes enlarged: the low-M window and its mirror image at the end of the period.
    for k, (lo, hi) in enumerate(((0, top), (1 - top, 1))):
        bx = fig.add_subplot(grid[1, k])
        sel_t, sel_c, sel_m = ((x >= lo - 1e-12) & (x <= hi + 1e-12) for x in (tf, cf, mf))
        bx.scatter(cf[sel_c], ce[sel_c], s=1.6, color=CUBE_COLOUR, lw=0, label="cube", rasterized=True)
        bx.scatter(tf[sel_t], te[sel_t], s=0.7, color=TORUS_COLOUR, lw=0, label="torus (drawn over the cube)", rasterized=True)
        bx.scatter(mf[sel_m], me[sel_m], s=11, facecolors="none", edgecolors="k", lw=0.4,
                   label="cube: a corner octet in a torus gap", rasterized=True)
        bx.set_xlim(lo, hi)
        bx.set_ylim(-4.1, 4.1)
        first, last = round(lo * p["period"]), round(hi * p["period"])
        bx.set_xlabel(r"$\phi/2\pi$ ($M = %d..%d$)" % (first, last))
        bx.set_ylabel("energy $E$")
        bx.set_title("the %s box, enlarged" % ("left" if k == 0 else "right"), fontsize=8.5)
        if k == 0:
            bx.legend(loc="upper center", bbox_to_anchor=(1.1, -0.16), ncol=3, markerscale=3, fontsize=7, frameon=False)
    save(fig, folder, "cube_vs_torus")


def butterfly_image(ax, flux, energy, period, lo, hi, bins=900, cmap="gray_r"):
    """A butterfly as an image, one pixel column per value of M (no aliasing stripes from points
    that fall between pixels), the grey level the number of states in each energy bin."""
    columns = period + 1
    counts, _, _ = np.histogram2d(flux, energy, bins=[columns, bins], range=[[-0.5 / period, 1 + 0.5 / period], [lo, hi]])
    image = np.log1p(counts.T)
    ax.imshow(image, origin="lower", aspect="auto", extent=(-0.5 / period, 1 + 0.5 / period, lo, hi), cmap=cmap, vmin=0, vmax=np.log1p(4),
              interpolation="nearest", rasterized=True)
    return counts


def onsite(folder, fig_json):
    f, e, _ = butterfly_points(os.path.join(folder, "spectrum.csv"))
    mirror = read_csv(os.path.join(folder, "mirror.csv"))
    p = fig_json["parameters"]
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7, 6.4), sharex=True, gridspec_kw={"height_ratios": [2.2, 1], "hspace": 0.12})
    butterfly_image(ax, f, e, p["period"], -0.1, 8.1)
    ax.axhline(4, color="#0072B2", lw=0.7, ls=":", label="$E = 4$: the centre of $E \\to 8 - E$ without the corners")
    ax.set_ylabel(r"energy $E$ (units of the hopping)")
    ax.set_title(f"Hofstadter spectrum with the onsite terms, $D - A_U$, $N_d = {p['Nd']}$ (grey level: states per bin, log scale)",
                 fontsize=8.5)
    ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    mf = np.array([float(r["flux"]) for r in mirror])
    md = np.array([float(r["deviation"]) for r in mirror])
    bx.scatter(mf, md, s=0.3, color="#D55E00", lw=0, rasterized=True)
    bx.axhline(0, color="0.5", lw=0.6)
    bx.set_xlabel(r"flux per plaquette $\phi/2\pi$")
    bx.set_ylabel(r"$E_k + E_{N-1-k} - 8$")
    bx.set_title(r"the broken symmetry: every mirrored pair's deviation (0 if $E \to 8 - E$ held; "
                 f"largest {fig_json['numbers']['asymmetry_about_4']:.3f})", fontsize=8.5)
    save(fig, folder, "onsite")


def butterfly_corners(folder, fig_json):
    f, e, rows = butterfly_points(os.path.join(folder, "butterfly.csv"))
    w = np.array([float(r["corner_weight"]) for r in rows])
    order = np.argsort(w)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    # Rasterized inside the vector PDF (half a million points), drawn in order of weight so that the
    # corner-localized states lie on top.
    sc = ax.scatter(f[order], e[order], c=w[order], s=0.6, lw=0, cmap="viridis", vmin=0, vmax=max(0.3, float(w.max())), rasterized=True)
    bar = fig.colorbar(sc, ax=ax)
    bar.set_label("corner weight: probability within %d links of a corner" % round((fig_json["parameters"]["Nd"] - 1) / 5), fontsize=8)
    ax.set_xlabel(r"flux per plaquette $\phi/2\pi$")
    ax.set_ylabel("energy $E$ (units of the hopping)")
    ax.set_title(f"Hofstadter butterfly of the $N_d = {fig_json['parameters']['Nd']}$ cube, $-A_U$, coloured by corner weight "
                 f"(an even spread: {fig_json['numbers']['even_share']:.3f})", fontsize=8.5)
    save(fig, folder, "butterfly_corners")


def unit_text(z):
    """A unit complex number as TeX: exactly 1, -1, i, -i, or e^{i k pi/4} when it is one (to 1e-9,
    far above the rounding of an eigenvalue of an exact unitary), else its argument over pi."""
    k = 4 * math.atan2(z.imag, z.real) / math.pi
    if abs(abs(z) - 1) < 1e-9 and abs(k - round(k)) < 1e-9:
        named = {0: "1", 2: "i", 4: "-1", -4: "-1", -2: "-i"}
        r = int(round(k))
        return named.get(r, r"e^{%si\pi/4}" % ("" if r == 1 else "-" if r == -1 else str(r)))
    return r"e^{i\pi \cdot %.4f}" % (k / 4)


def corner_state(folder, fig_json):
    states = fig_json["numbers"]["states"]
    fig = plt.figure(figsize=(3.4 * len(states) + 0.9, 3.9))
    # N |psi_i|^2: 1 for an even spread over the N sites, so that meshes of different N compare on one scale.
    densities = [np.array([float(r["density"]) for r in read_csv(os.path.join(folder, s["density"]))]) for s in states]
    densities = [d * len(d) for d in densities]
    vmax = max(float(np.max(d)) for d in densities)
    for k, s in enumerate(states):
        points = read_sites(os.path.join(folder, s["sites"]))
        ax = fig.add_subplot(1, len(states), k + 1, projection="3d")
        draw_cube_3d(ax, points, densities[k], s["Nd"], vmax=vmax)
        lam = complex(*s["lambda"])
        ax.set_title(f"$N_d = {s['Nd']}$: the $T_2$ member of {s['group_label']}\n"
                     f"$E = {s['energy']:.4f}$, $\\lambda_{{C_4}} = {unit_text(lam)}$\n"
                     f"corner weight {s['corner_weight']:.3f} (even spread {s['even_share']:.3f})", fontsize=7.5)
    sm = plt.cm.ScalarMappable(cmap="gray_r", norm=plt.Normalize(0, vmax))
    bar = fig.colorbar(sm, ax=fig.axes, shrink=0.6, pad=0.02)
    bar.set_label(r"$N|\psi_i|^2$ (1: an even spread over the $N$ sites)", fontsize=7.5)
    bar.ax.tick_params(labelsize=7)
    fig.suptitle(f"$|\\psi|^2$ of a corner state, $M = {fig_json['parameters']['M']}$, pure hopping $-A_U$", y=1.04, fontsize=9)
    save(fig, folder, "corner_state")


def energy_text(e, decimals=3):
    """E to `decimals` places, with a value that rounds to zero printed as 0 (no "-0.000": the sign
    of a rounding-level ground-state energy differs between machines)."""
    return f"{0.0 if abs(e) < 0.5 * 10 ** -decimals else e:.{decimals}f}"


def phase_wheel(fig, rect):
    """The colour key of domain_colour: hue = arg psi around the wheel, brightness = |psi| outwards."""
    wx = fig.add_axes(rect)
    x, y = np.meshgrid(np.linspace(-1, 1, 241), np.linspace(-1, 1, 241))
    psi = (x + 1j * y).astype(complex)
    psi[np.abs(psi) > 1] = np.nan  # transparent outside the unit disc
    wx.imshow(domain_colour(psi), origin="lower", extent=(-1, 1, -1, 1), interpolation="bilinear")
    wx.set_aspect("equal")
    wx.set_axis_off()
    for angle, name in ((0, "0"), (np.pi / 2, r"$\pi/2$"), (np.pi, r"$\pi$"), (-np.pi / 2, r"$-\pi/2$")):
        wx.text(1.28 * np.cos(angle), 1.28 * np.sin(angle), name, ha="center", va="center", fontsize=7)
    wx.set_title(r"$\arg\psi$ (hue), $|\psi|$ (brightness)", fontsize=7, pad=14)
    return wx


def gallery_page(folder, spectrum, nd):
    index = json.load(open(os.path.join(folder, spectrum["index"])))
    points = read_sites(os.path.join(folder, "sites.csv"))
    panels = []
    for m in index["manifolds"]:
        V = np.load(os.path.join(folder, m["file"]))
        for j in range(V.shape[1]):
            panels.append((m, j, V[:, j]))
    cols = 4  # two states per row, each as 3D density and unfolded phase
    rows = (len(panels) + 1) // 2
    fig = plt.figure(figsize=(11, 2.6 * rows + 0.9))
    # One grey scale for the page, in N |psi|^2 (1 = an even spread; the constant state is mid-grey).
    n = len(points)
    vmax = max(2.0, max(float(np.max(np.abs(psi) ** 2)) * n for _, _, psi in panels))
    for k, (m, j, psi) in enumerate(panels):
        lam = complex(np.cos(np.pi * m["lambda_phase_over_pi"][j]), np.sin(np.pi * m["lambda_phase_over_pi"][j]))
        title = f"{IRREP_TEX.get(m['label'], m['label'])}, $E = {energy_text(m['eigenvalues'][j])}$, $\\lambda_{{C_4}} = {unit_text(lam)}$"
        ax = fig.add_subplot(rows, cols, 2 * k + 1, projection="3d")
        draw_cube_3d(ax, points, n * np.abs(psi) ** 2, nd, vmax=vmax)
        ax.set_title(title, fontsize=8)
        bx = fig.add_subplot(rows, cols, 2 * k + 2)
        bx.imshow(domain_colour(net_raster(points, psi, nd)), origin="lower", interpolation="nearest",
                  extent=(-1.5 - 0.5 / (nd - 1), 2.5 + 0.5 / (nd - 1), -1.5 - 0.5 / (nd - 1), 1.5 + 0.5 / (nd - 1)))
        bx.set_aspect("equal")
        bx.set_axis_off()
        bx.set_title(r"unfolded: hue $\arg\psi$, brightness $|\psi|$", fontsize=7)
    fig.suptitle(f"Wavefunction gallery, $M = {index['M']}$, $N_d = {nd}$: the lowest manifold of each irrep, in the $C_4$ eigenbasis",
                 y=1.0)
    fig.tight_layout(rect=(0, 0.9 / (2.6 * rows + 0.9), 1, 1))
    # The keys, below the panels: the grey scale of the densities and the phase wheel.
    gx = fig.add_axes((0.12, 0.25 / (2.6 * rows + 0.9), 0.3, 0.12 / (2.6 * rows + 0.9)))
    bar = fig.colorbar(plt.cm.ScalarMappable(cmap="gray_r", norm=plt.Normalize(0, vmax)), cax=gx, orientation="horizontal")
    bar.set_label(r"$N|\psi_i|^2$ on the cubes (1: an even spread over the $N$ sites)", fontsize=7.5)
    bar.ax.tick_params(labelsize=7)
    phase_wheel(fig, (0.62, 0.05 / (2.6 * rows + 0.9), 0.12, 0.75 / (2.6 * rows + 0.9)))
    return fig


def gallery(folder, fig_json):
    nd = fig_json["parameters"]["Nd"]
    spectra = fig_json["numbers"]["spectra"]
    main = next((s for s in spectra if s["M"] == 4), spectra[-1])
    with PdfPages(os.path.join(folder, "gallery.pdf")) as pdf:
        for s in spectra:
            fig = gallery_page(folder, s, nd)
            fig.savefig(os.path.join(folder, "gallery_M%02d.png" % s["M"]), bbox_inches="tight")
            pdf.savefig(fig, bbox_inches="tight")
            if s is main:
                fig.savefig(os.path.join(folder, "gallery.png"), bbox_inches="tight")
            plt.close(fig)


# ---- the Platonic surfaces ---------------------------------------------------------------------

# Okabe-Ito colours (distinguishable with the common colour-vision deficiencies) and distinct shapes:
# the k-th irrep of a surface's table in order of appearance gets the k-th pair.
SURFACE_COLOURS = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000", "#F0E442", "#7F7F7F"]
SURFACE_MARKERS = ["o", "s", "D", "^", "v", "P", "h", "*", "<"]


def content_of(text):
    """"A:1 T:2" -> [("A", 1), ("T", 2)]; [] for "unresolved"."""
    if text == "unresolved":
        return []
    return [(part.split(":")[0], int(part.split(":")[1])) for part in text.split()]


def irrep_tex(name):
    """1F3/2 -> ${}^{1}F_{3/2}$, E1/2 -> $E_{1/2}$, T1 -> $T_1$ (the tables' notation)."""
    pre = ""
    if name[0].isdigit() and len(name) > 1 and name[1].isalpha():
        pre, name = "{}^{%s}" % name[0], name[1:]
    head = name.rstrip("0123456789/")
    sub = name[len(head):]
    return "$" + pre + head + ("_{%s}" % sub if sub else "") + "$"


def surface_irreps(folder, fig_json):
    rows = read_csv(os.path.join(folder, "manifolds.csv"))
    surfaces = fig_json["parameters"]["surfaces"]
    fig, axes = plt.subplots(1, len(surfaces), figsize=(3.6 * len(surfaces), 4.6))
    for ax, info in zip(axes, surfaces):
        name = info["surface"]
        mine = [r for r in rows if r["surface"] == name]
        styles = {}
        for r in mine:
            for irrep, _ in content_of(r["content"]):
                if irrep not in styles:
                    k = len(styles)
                    styles[irrep] = (SURFACE_MARKERS[k % len(SURFACE_MARKERS)], SURFACE_COLOURS[k % len(SURFACE_COLOURS)])
        Ms = sorted({int(r["M"]) for r in mine})
        for n in range(3):
            ax.plot(Ms, [(2 * n + 1) * m for m in Ms], ls=(0, (4, 3)), color="0.75", lw=0.8, zorder=1)
        for r in mine:
            parts = content_of(r["content"])
            x0, y = int(r["M"]), float(r["scaled"])
            if not parts:
                ax.scatter([x0], [y], marker="$?$", color="0.3", s=30, zorder=3)
                continue
            # A manifold holding several irreps: their symbols side by side about x = M, one per
            # copy, so that an exactly degenerate Landau level shows its whole content.
            symbols = [irrep for irrep, mult in parts for _ in range(mult)]
            width = 0.16
            for j, irrep in enumerate(symbols):
                marker, colour = styles[irrep]
                ax.scatter([x0 + (j - (len(symbols) - 1) / 2) * width], [y], marker=marker, color=colour, s=22,
                           edgecolors="white", linewidths=0.3, zorder=3)
        for irrep, (marker, colour) in styles.items():
            ax.scatter([], [], marker=marker, color=colour, s=22, label=irrep_tex(irrep))
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=4, frameon=False, fontsize=7, handletextpad=0.2,
                  columnspacing=0.8)
        ax.set_xticks(Ms)
        ax.set_xlabel("monopole number M")
        ax.set_title(f"{name} ({info['group']}, N_d = {info['Nd']})")
        # One energy scale for the four panels (the lines n = 0, 1, 2 and a margin); how many
        # manifolds lie above it is said in the panel.
        top = 5 * max(Ms) + 15
        ax.set_ylim(-2, top)
        above = sum(1 for r in mine if float(r["scaled"]) > top)
        if above:
            ax.text(0.02, 0.98, f"{above} of {len(mine)} manifolds above {top}", transform=ax.transAxes, va="top", fontsize=6.5)
    axes[0].set_ylabel(r"$E\,A/2\pi$   (lines: $(2n+1)M$)")
    fig.suptitle("The lowest manifolds on four Platonic surfaces, labelled by the irreps of T, O, I (even M) and 2T, 2O, 2I (odd M)",
                 y=1.01)
    fig.tight_layout()
    save(fig, folder, "surface_irreps")


def surface_landau_levels(folder, fig_json):
    spectrum = read_csv(os.path.join(folder, "spectrum.csv"))
    counts = read_csv(os.path.join(folder, "counts.csv"))
    surfaces = fig_json["parameters"]["surfaces"]
    mmax = fig_json["parameters"]["Mmax"]
    profiles = read_csv(os.path.join(folder, "profiles.csv"))
    fig, axes = plt.subplots(3, len(surfaces), figsize=(3.6 * len(surfaces), 9), gridspec_kw={"height_ratios": [3, 1.3, 1.3]})
    for k, info in enumerate(surfaces):
        name = info["surface"]
        ax, bx, px = axes[0][k], axes[1][k], axes[2][k]
        threshold = info["enrichment"] * info["even_share"]
        rows = [r for r in spectrum if r["surface"] == name]
        M = np.array([int(r["M"]) for r in rows])
        E = np.array([float(r["energy"]) for r in rows])
        w = np.array([float(r["vertex_weight"]) for r in rows])
        at_vertex = w >= threshold
        ax.scatter(M[~at_vertex], E[~at_vertex], s=6, marker="_", color="0.35", lw=0.5, zorder=2)
        ax.scatter(M[at_vertex], E[at_vertex], s=9, marker="o", facecolors="none", edgecolors="#D55E00", lw=0.6, zorder=3,
                   label=f"vertex-localized (weight $\\geq$ {threshold:.2f})")
        Ms = np.linspace(0, mmax, 100)
        for n, style in ((0, "-"), (1, "--"), (2, ":")):
            # Drawn beside the data, not over it: thin, behind, so the broadening stays visible.
            ax.plot(Ms, (2 * n + 1) * Ms, style, color="#0072B2", lw=0.6, alpha=0.7, zorder=1,
                    label=f"$E_{n} = {2 * n + 1 if n else ''}M$")
        nu_line = info["first_cone_level_value"]
        ax.plot(Ms, nu_line * Ms, ls=(0, (6, 2)), color="#D55E00", lw=0.7, zorder=1,
                label=f"cone m = -1: $(1+2\\nu)M$, $\\nu$ = {info['cone_nu']}")
        ax.set_ylim(0, 7 * max(mmax, 1))
        ax.set_title(f"{name}: N_d = {info['Nd']}, {info['sites']} sites\n{info['vertices']} vertices, {info['valence']} faces each")
        if k == 0:
            ax.set_ylabel(r"$E\,A/2\pi$")
        ax.legend(loc="upper left", fontsize=6, frameon=True, framealpha=0.9, edgecolor="none")
        c = [r for r in counts if r["surface"] == name]
        cm = [int(r["M"]) for r in c]
        bx.plot(cm, [int(r["lll_states"]) for r in c], "o", ms=2.5, color="#0072B2", label="broadened LLL (below 2M)")
        bx.plot(cm, [int(r["expected"]) for r in c], "-", color="#0072B2", lw=0.6, label="M + 1")
        bx.plot(cm, [int(r["in_gap"]) for r in c], "s", ms=2.5, color="0.4", label="between n = 1 and 2")
        bx.plot(cm, [int(r["in_gap_at_vertices"]) for r in c], "x", ms=3.5, color="#D55E00", label="... vertex-localized")
        bx.axhline(info["predicted_in_gap"], color="#D55E00", lw=0.6, ls=":",
                   label=f"cone prediction: {info['predicted_in_gap']}" + (" (one per vertex)" if info["predicted_in_gap"] else ""))
        bx.set_xlabel("monopole number M")
        if k == 0:
            bx.set_ylabel("states")
        bx.legend(loc="upper left", fontsize=5.5, frameon=False)
        # Where the in-gap states sit: their density at graph distance d from the nearest vertex,
        # relative to an even spread, at up to three values of M (the largest with such states).
        mine = [r for r in profiles if r["surface"] == name]
        with_states = sorted({int(r["M"]) for r in mine})
        shown = with_states[-1:] + [m for m in (with_states[len(with_states) // 2], with_states[0]) if with_states] if with_states else []
        h = 1 / (info["Nd"] - 1)
        for j, m in enumerate(dict.fromkeys(shown)):
            pr = [r for r in mine if int(r["M"]) == m]
            px.plot([int(r["distance"]) * h for r in pr], [float(r["in_gap_profile"]) for r in pr], "o-", ms=2, lw=0.8,
                    color=SURFACE_COLOURS[j], label=f"M = {m}")
            lb = math.sqrt(info["area"] / (2 * math.pi * m))
            px.axvline(lb, color=SURFACE_COLOURS[j], lw=0.5, ls=":")
        px.axhline(1, color="0.5", lw=0.6)
        px.set_xlabel("distance from the nearest vertex (graph distance x h)")
        if k == 0:
            px.set_ylabel("in-gap density / even")
        if shown:
            px.legend(loc="upper right", fontsize=6, frameon=False, title="dotted: $\\ell_B$", title_fontsize=6)
        else:
            px.text(0.5, 0.5, "no states between n = 1 and n = 2", transform=px.transAxes, ha="center", fontsize=7)
    fig.suptitle("Landau-level fans of the Platonic surfaces, in units of $2\\pi/A$ (unit edge), with the vertex states counted", y=1.0)
    fig.tight_layout()
    save(fig, folder, "surface_landau_levels")


def draw_mesh_3d(ax, points, triangles, vertices, colours, view):
    """The closed surface seen from direction `view` (a unit vector): only the triangles facing the
    viewer (outward normal towards it) are drawn, each in the colour given per triangle."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    P = points[triangles]
    normals = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    facing = normals @ view
    front = facing > 0
    # A little shading by the angle to the viewer, so that the faces read as a solid.
    shaded = np.array(colours, dtype=float)
    shaded[:, :3] *= (0.72 + 0.28 * np.clip(facing, 0, 1))[:, None]
    ax.add_collection3d(Poly3DCollection(P[front], facecolors=shaded[front], edgecolors=shaded[front], linewidths=0.25))
    # The solid's edges on the visible side: pairs of solid vertices at unit distance (unit edge).
    corners = points[vertices]
    for a in range(len(corners)):
        for b in range(a + 1, len(corners)):
            mid = (corners[a] + corners[b]) / 2
            if abs(np.linalg.norm(corners[a] - corners[b]) - 1) < 1e-6 and mid @ view > 0:
                ax.plot(*np.stack([corners[a], corners[b]]).T * 1.004, color="0.35", lw=0.6)
    r = np.max(np.abs(points))
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r)
    ax.set_zlim(-r, r)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=math.degrees(math.asin(view[2])), azim=math.degrees(math.atan2(view[1], view[0])))
    ax.set_axis_off()


def surface_gallery_page(folder, page, M):
    sites = read_csv(os.path.join(folder, page["sites"]))
    points = np.array([[float(r[k]) for k in ("x", "y", "z")] for r in sites])
    vertex_of = [int(r["vertex"]) for r in sites]
    vertex0 = points[vertex_of.index(0)]
    vertices = [i for i, v in enumerate(vertex_of) if v >= 0]
    triangles = np.array([[int(r[k]) for k in ("a", "b", "c")] for r in read_csv(os.path.join(folder, page["triangles"]))])
    psi_all = np.load(os.path.join(folder, page["psi"]))
    # Seen from a direction near vertex 0 (the rotation axis), tilted so that the axis is visible.
    axis = vertex0 / np.linalg.norm(vertex0)
    side = np.cross(axis, [0.3, 0.5, 0.8])
    side /= np.linalg.norm(side)
    view = axis * math.cos(0.2) + side * math.sin(0.2)
    states = [(m, s) for m in page["manifolds"] for s in m["states"]]
    cols, per_row = 4, 2
    rows = (len(states) + per_row - 1) // per_row
    fig = plt.figure(figsize=(10, 2.25 * rows + 0.6))
    density_map = plt.get_cmap("magma_r")
    for k, (m, s) in enumerate(states):
        psi = psi_all[:, k]
        tri_psi = psi[triangles].mean(axis=1)
        dens = (np.abs(psi) ** 2)[triangles].mean(axis=1)
        lam = s["lambda_phase_over_pi"]
        title = f"{irrep_label_tex(m['label'])}  E = {s['energy']:.3f}\n$\\lambda = e^{{i\\pi({lam:+.3f})}}$, vertex weight {s['vertex_weight']:.2f}"
        ax = fig.add_subplot(rows, cols, 2 * k + 1, projection="3d")
        draw_mesh_3d(ax, points, triangles, vertices, density_map(dens / (dens.max() or 1.0)), view)
        ax.scatter(*(vertex0 * 1.02), color="#0072B2", s=12, depthshade=False)
        ax.set_title(title, fontsize=7)
        bx = fig.add_subplot(rows, cols, 2 * k + 2, projection="3d")
        draw_mesh_3d(bx, points, triangles, vertices, domain_colour(tri_psi), view)
        bx.scatter(*(vertex0 * 1.02), color="white", edgecolors="k", s=12, depthshade=False)
        bx.set_title("hue = arg psi, brightness |psi|", fontsize=6)
    # The two scales, once per page: |psi|^2 relative to its maximum, and the phase wheel.
    cax = fig.add_axes([0.15, 0.005, 0.3, 0.012])
    fig.colorbar(plt.cm.ScalarMappable(cmap=density_map), cax=cax, orientation="horizontal").set_label(
        r"$|\psi|^2 / \max|\psi|^2$ (left panels)", fontsize=7)
    wax = fig.add_axes([0.62, -0.035, 0.07, 0.07])
    t, r = np.meshgrid(np.linspace(-np.pi, np.pi, 181), np.linspace(0, 1, 40))
    wax.imshow(domain_colour(r * np.exp(1j * t)).transpose(1, 0, 2)[::-1], extent=(0, 1, -np.pi, np.pi), aspect="auto")
    wax.set_xticks([0, 1])
    wax.set_xticklabels(["0", "max"], fontsize=6)
    wax.set_yticks([-np.pi, 0, np.pi])
    wax.set_yticklabels([r"$-\pi$", "0", r"$\pi$"], fontsize=6)
    wax.set_xlabel(r"$|\psi|$", fontsize=6)
    wax.set_ylabel(r"arg $\psi$", fontsize=6)
    fig.suptitle(f"{page['surface']}, M = {M}, N_d = {page['Nd']} ({page['group']}): the lowest manifolds in the eigenbasis of the "
                 f"rotation by $2\\pi/{page['valence']}$ about the marked vertex", y=1.0, fontsize=9)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.93, bottom=0.06, wspace=0.05, hspace=0.35)
    return fig


def irrep_label_tex(label):
    """A label "E1/2+1F3/2" -> the irreps in the tables' notation joined by (+)."""
    if label == "unresolved":
        return label
    out = []
    for part in label.split("+"):
        # A leading multiplicity is a digit followed by an irrep whose own name may start with a
        # digit (2E of T): the table's names decide, so the label is drawn as written.
        out.append(irrep_tex(part) if not (part[0].isdigit() and len(part) > 2 and part[1].isdigit()) else part)
    return r" $\oplus$ ".join(out)


def surface_gallery(folder, fig_json):
    M = fig_json["parameters"]["M"]
    with PdfPages(os.path.join(folder, "surface_gallery.pdf")) as pdf:
        for page in fig_json["numbers"]["pages"]:
            fig = surface_gallery_page(folder, page, M)
            fig.savefig(os.path.join(folder, "surface_gallery_%s.png" % page["surface"]), bbox_inches="tight")
            pdf.savefig(fig, bbox_inches="tight")
            if page["surface"] == "icosahedron":
                fig.savefig(os.path.join(folder, "surface_gallery.png"), bbox_inches="tight")
            plt.close(fig)


FIGURES = {f.__name__: f for f in (link_variables, low_energy_irreps, landau_levels, lll_splitting, cube_vs_torus,
                                   corner_state, onsite, gallery, butterfly_corners, surface_irreps, surface_landau_levels,
                                   surface_gallery)}


def main():
    if len(sys.argv) != 2:
        print("usage: plot_figures.py DIR", file=sys.stderr)
        return 2
    folder = sys.argv[1]
    fig_json = json.load(open(os.path.join(folder, "figure.json")))
    name = fig_json["name"]
    if name not in FIGURES:
        print(f"plot_figures.py: unknown figure '{name}'", file=sys.stderr)
        return 2
    FIGURES[name](folder, fig_json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
