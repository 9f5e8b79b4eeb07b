"""The catalogue of the alternative derivative forms of a phugoid aircraft file.

The keys (as the textbooks name them) by which a ``[dimensional]`` table may give a
derivative in another form than the w/v-based absolute one of :mod:`phugoid.io.schema`
(Nelson's alpha/beta-based ones, u-dot derivatives, primed lateral ones), and Cook's
nondimensional derivatives in a ``[nondimensional]`` table.  Entries as in
:mod:`phugoid.io.schema`: key -> (dimension, required, description); ``CANONICAL`` names the
derivative each one gives, so that two forms of one derivative are refused
(``docs/aircraft-format.md`` lists every key; ``tests/test_format_forms.py`` checks it).
"""
from __future__ import annotations

from phugoid.core.derivative_forms import ALPHA_BETA
from phugoid.io.schema import CONTROLS

# [dimensional]: Nelson's alpha- and beta-based derivatives, u-dot derivatives ------------
DIM_ALT_LON = {
    "X_alpha": (("force", "control"), False, "dX/dalpha = U0 X_w (stability axes)"),
    "Z_alpha": (("force", "control"), False, "dZ/dalpha = U0 Z_w (stability axes)"),
    "M_alpha": (("moment", "control"), False, "dM/dalpha = U0 M_w (stability axes)"),
    "X_alphadot": (("force", "rate"), False, "dX/dalpha_dot = U0 X_wdot (stability axes)"),
    "Z_alphadot": (("force", "rate"), False, "dZ/dalpha_dot = U0 Z_wdot (stability axes)"),
    "M_alphadot": (("moment", "rate"), False, "dM/dalpha_dot = U0 M_wdot (stability axes)"),
    "Xu_dot": (("force", "accel"), False, "dX/du_dot"),
    "Zu_dot": (("force", "accel"), False, "dZ/du_dot"),
    "Mu_dot": (("moment", "accel"), False, "dM/du_dot"),
}
DIM_ALT_LAT = {
    "Y_beta": (("force", "control"), False, "dY/dbeta = V Y_v"),
    "L_beta": (("moment", "control"), False, "dL/dbeta = V L_v"),
    "N_beta": (("moment", "control"), False, "dN/dbeta = V N_v"),
}
#: primed lateral derivatives: per unit inertia by definition (p_dot and r_dot per unit of the variable)
DIM_PRIMED = {
    "Lv_prime": (("prime", "velocity"), False, "L'_v: p_dot per unit v, (L/Ix + (Ixz/Ix) N/Iz)/(1 - Ixz^2/(Ix Iz))"),
    "Nv_prime": (("prime", "velocity"), False, "N'_v: r_dot per unit v, (N/Iz + (Ixz/Iz) L/Ix)/(1 - Ixz^2/(Ix Iz))"),
    "L_beta_prime": (("prime", "control"), False, "L'_beta = V L'_v"),
    "N_beta_prime": (("prime", "control"), False, "N'_beta = V N'_v"),
    "Lp_prime": (("prime", "rate"), False, "L'_p"), "Np_prime": (("prime", "rate"), False, "N'_p"),
    "Lr_prime": (("prime", "rate"), False, "L'_r"), "Nr_prime": (("prime", "rate"), False, "N'_r"),
}
for _s, (_name, _ax) in CONTROLS.items():
    if _ax == "lateral":
        for _f in ("L", "N"):
            DIM_PRIMED[f"{_f}_{_s}_prime"] = (("prime", "control"), False, f"{_f}'_{_s}: primed, per {_name} deflection")

#: every alternative key -> the canonical absolute w/v-based key it gives (L_beta_prime -> Lv)
CANONICAL = {**{k: v for k, v in ALPHA_BETA.items() if not k.endswith("_prime")},
             **{k: ALPHA_BETA.get(k, k)[:-6] for k in DIM_PRIMED}}

# [nondimensional]: Cook's nondimensional ("dressed") derivatives --------------------------
#: the axes option of [nondimensional]; Cook's derivatives need it, Roskam's are stability-axis
NONDIM_AXES = {"axes": ("text", False, "axes of Cook's derivatives: `body` or `stability` (Cook's wind axes); required with them; Roskam's C-derivatives are stability-axis only")}
_LEN = {"X": "", "Z": "", "M": " c"}
COOK_LON = {
    **{f"{f}u": ("none", True, f"Cook's {f}u = d{f}/du / (rho V S{_LEN[f]}/2)") for f in "XZM"},
    **{f"{f}w": ("none", True, f"Cook's {f}w = d{f}/dw / (rho V S{_LEN[f]}/2)") for f in "XZM"},
    **{f"{f}q": ("none", f == "M", f"Cook's {f}q = d{f}/dq / (rho V S{_LEN[f]} c/2)") for f in "XZM"},
    **{f"{f}w_dot": ("none", False, f"Cook's {f}w_dot = d{f}/dw_dot / (rho S{_LEN[f]} c/2)") for f in "XZM"},
    **{f"{f}u_dot": ("none", False, f"Cook's {f}u_dot = d{f}/du_dot / (rho S{_LEN[f]} c/2)") for f in "XZM"},
}
_LLEN = {"Y": "", "L": " b", "N": " b"}
COOK_LAT = {
    **{f"{f}v": ("none", True, f"Cook's {f}v = d{f}/dv / (rho V S{_LLEN[f]}/2)") for f in "YLN"},
    **{f"{f}p": ("none", f != "Y", f"Cook's {f}p = d{f}/dp / (rho V S{_LLEN[f]} b/2)") for f in "YLN"},
    **{f"{f}r": ("none", f != "Y", f"Cook's {f}r = d{f}/dr / (rho V S{_LLEN[f]} b/2)") for f in "YLN"},
}
for _s, (_name, _ax) in CONTROLS.items():
    if _ax == "longitudinal":
        for _f in "XZM":
            COOK_LON[f"{_f}_{_s}"] = ("none", False, f"Cook's {_f}_{_s} = d{_f}/d({_name}) / (rho V^2 S{_LEN[_f]}/2)")
    else:
        for _f in "YLN":
            COOK_LAT[f"{_f}_{_s}"] = ("none", False, f"Cook's {_f}_{_s} = d{_f}/d({_name}) / (rho V^2 S{_LLEN[_f]}/2)")

# [matrix.*]: the axes and the angle convention of a matrix given directly ------------------
MATRIX_OPTIONS = {
    "axes": ("text", False, "axes of the states: `stability` (default) or `body` (u, w, p, r and the Euler angles of the body axes; turned exactly into stability axes through alpha)"),
    "angles": ("text", False, "unit of every angle, angular rate and surface deflection: `rad` (rad, rad/s) or `deg` (deg, deg/s); then `state_units` may be left out (speeds and lengths in the file's units)"),
}
