"""The paper's own benchmark numbers (Shanthi & Hermans, RA-L 2024, §V-A), for the report to set beside ours.

Only numbers stated in the paper's text are here. The other success rates (sequential and sampling place
success, every grasp success) appear only as bars in its figures, whose images are not in the source we have
(``paper/pick-and-place-planning.tex``), so they are ``None`` and the report prints "—". Figures are cited by
their LaTeX labels because the source does not fix their printed numbers (an ``\\input{intro-fig}`` precedes them).
Run times are the paper's per-method "run time" (mean ± sd over the executions); we set our planning time
(``plan_time_s``) beside them.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperMethod:
    place_success: float | None = None
    grasp_success: float | None = None
    time_mean_s: float | None = None
    time_sd_s: float | None = None
    ran: bool = True


@dataclass(frozen=True)
class PaperSuite:
    n: int  # executions per method
    source: str
    methods: dict[str, PaperMethod]
    remarks: str = ""


PAPER: dict[str, PaperSuite] = {
    "unreachable_target": PaperSuite(
        n=30,
        source=(
            "§V-A.1 'Place to an unreachable target' (text); success bars: figure fig:benchmark_suc, "
            "likelihoods: fig:benchmark_cost, executions: fig:execs"
        ),
        methods={
            "joint": PaperMethod(place_success=0.80, time_mean_s=58.21, time_sd_s=26.83),
            "sequential": PaperMethod(time_mean_s=71.48, time_sd_s=37.27),
            "sampling": PaperMethod(time_mean_s=39.93, time_sd_s=5.63),
        },
        remarks=(
            "The text gives joint's 80% place success; sequential and sampling are 'significantly' lower and "
            "joint and sequential have 'comparable grasp success rates' (bars only). Sampling: 450 samples."
        ),
    ),
    "clutter_pack": PaperSuite(
        n=16,
        source=(
            "§V-A.2 'Pick from clutter' with the packing cost (text); success bars: fig:pack_suc, "
            "likelihoods: fig:pack_cost"
        ),
        methods={
            "joint": PaperMethod(place_success=0.69, time_mean_s=82.01, time_sd_s=28.94),
            "sequential": PaperMethod(time_mean_s=73.59, time_sd_s=39.74),
            "sampling": PaperMethod(ran=False),
        },
        remarks=(
            "The text gives joint's 69% place success (11 of 16); sequential is 'significantly' lower (bars only). "
            "Sampling was not run: its grasp sampler could not avoid the pick-scene clutter."
        ),
    ),
}
