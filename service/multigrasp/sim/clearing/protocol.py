"""The paper's trial protocol (Sec. VI) as pure logic: when to regenerate, when to stop.

Why pure: the stopping rules decide every number in Table II, so they are tested on scripted
sequences (tests/sim/test_clearing.py) without a simulator or a service in the loop.

* **Regenerate** — if the service finds nothing feasible, or none of the top 25 grasps is
  reachable, candidate generation is repeated up to two more times, each time with twice as
  many candidates (``candidate_rounds``). "Nothing feasible" is handled by the service itself
  (its ``max_retries`` doubles k server-side); "top 25 unreachable" is handled here.
* **Stop** a trial when (1) the same failure on the same object with the same grasp type
  happens three times in a row, (2) three consecutive attempts find no reachable grasp, or
  (3) the table is clear. A cap on attempts guards against a protocol that never ends (it is
  reported as its own stop reason, never silently).
"""

from __future__ import annotations

from dataclasses import dataclass, field

CLEARED = "cleared"
REPEATED_FAILURE = "repeated_failure"
NO_REACHABLE = "no_reachable_grasp"
ATTEMPT_CAP = "attempt_cap"


@dataclass(frozen=True)
class Rules:
    repeats: int = 3  # identical failures in a row that end a trial
    unreachable: int = 3  # consecutive planning failures that end a trial
    top_n: int = 25  # grasps tried for reachability per round
    rounds: int = 3  # candidate generation rounds (1 + 2 regenerations)
    k: int = 400  # candidates in the first round
    max_attempts: int = 60  # safety cap (the paper's trials averaged 11–13 attempts)

    def candidate_rounds(self) -> list[int]:
        """k for each generation round: 400, 800, 1600 by default."""
        return [self.k * 2**r for r in range(self.rounds)]


@dataclass
class TrialProtocol:
    """Feed it what happened; ask it whether to stop. One instance per trial."""

    rules: Rules = field(default_factory=Rules)
    attempts: list[tuple[object, str, str]] = field(default_factory=list)  # (object, type, cause)
    unreachable_streak: int = 0
    planning_failures: int = 0

    def record_attempt(self, obj: object, grasp_type: str, cause: str) -> None:
        """An executed grasp: the object it aimed at, its type and its outcome/cause
        (``"success"`` or a failure cause)."""
        self.attempts.append((obj, grasp_type, cause))
        self.unreachable_streak = 0

    def record_no_reachable(self) -> None:
        """A planning step that, after every generation round, found no reachable grasp."""
        self.unreachable_streak += 1
        self.planning_failures += 1

    def repeated_failure(self) -> bool:
        n = self.rules.repeats
        if len(self.attempts) < n:
            return False
        last = self.attempts[-n:]
        return last[0][2] != "success" and all(a == last[0] for a in last)

    def stop_reason(self, remaining_objects: int) -> str | None:
        """Why the trial ends now, or None to go on."""
        if remaining_objects <= 0:
            return CLEARED
        if self.repeated_failure():
            return REPEATED_FAILURE
        if self.unreachable_streak >= self.rules.unreachable:
            return NO_REACHABLE
        if len(self.attempts) >= self.rules.max_attempts:
            return ATTEMPT_CAP
        return None


def choose_reachable(grasps: list, is_reachable, top_n: int = 25):
    """The first of the ``top_n`` best grasps that ``is_reachable(g) -> (bool, why)`` accepts,
    and the reasons the ones before it were rejected: ``(grasp | None, [why, ...])``."""
    rejected = []
    for g in list(grasps)[:top_n]:
        ok, why = is_reachable(g)
        if ok:
            return g, rejected
        rejected.append(why)
    return None, rejected


__all__ = [
    "ATTEMPT_CAP",
    "CLEARED",
    "NO_REACHABLE",
    "REPEATED_FAILURE",
    "Rules",
    "TrialProtocol",
    "choose_reachable",
]
