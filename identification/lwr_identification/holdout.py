"""Which samples are fitted and which are held out to judge the fit.

A model is judged on data it was not fitted on, in whole segments:
  speed            the faster half of the samples is held out: a sample's speed is its largest
                   |qd_j| / max|qd_j| over the joints (each joint's rate relative to the fastest it
                   gets in the fitted recordings), and the threshold is the median over all of them.
                   The model must then carry over to faster motion than it was fitted on.
  windows:SECONDS  alternate windows of that length, from each recording's start, are fitted
                   and held out (the first is fitted).
  none             everything is fitted (no held-out segment; --check recordings still judge).
Inside the fitted samples, the regularisation is chosen on the faster third of them (fitted on
the slower two thirds): the same question, asked without looking at the held-out data.
"""

from dataclasses import dataclass

import numpy as np


class HoldOutError(ValueError):
    """A hold-out protocol that cannot be parsed or applied."""


@dataclass(frozen=True)
class Protocol:
    kind: str            # "speed", "windows" or "none"
    window_s: float = 0.0
    # for "speed": the normalising rates [rad/s] and the threshold, set by fix() from the fitted recordings
    rate_scale: tuple = ()
    threshold: float = 0.0

    @staticmethod
    def parse(text):
        if text == "speed":
            return Protocol("speed")
        if text == "none":
            return Protocol("none")
        if text.startswith("windows:"):
            try:
                w = float(text.split(":", 1)[1])
            except ValueError:
                w = float("nan")
            if not (w > 0.0 and np.isfinite(w)):
                raise HoldOutError(f"'{text}': the window length must be a positive number of seconds")
            return Protocol("windows", window_s=w)
        raise HoldOutError(f"unknown hold-out protocol '{text}' (speed, windows:SECONDS or none)")

    def describe(self):
        if self.kind == "speed":
            return (f"the faster half of the samples held out (speed = max_j |qd_j| / s_j with s_j = "
                    f"{', '.join(f'{s:.3f}' for s in self.rate_scale)} rad/s; held out above {self.threshold:.4f})")
        if self.kind == "windows":
            return f"alternate {self.window_s:g} s windows fitted and held out (the first fitted)"
        return "nothing held out"

    def fix(self, recordings):
        """The protocol with its data-dependent constants taken from the fitted recordings."""
        if self.kind != "speed":
            return self
        scale = np.max([np.abs(r.qd).max(axis=0) for r in recordings], axis=0)
        if not np.all(scale > 0.0):
            still = [j + 1 for j in range(len(scale)) if not scale[j] > 0.0]
            raise HoldOutError(f"joint(s) {still} never move in the fitted recordings: the speed split needs motion")
        p = Protocol("speed", rate_scale=tuple(float(s) for s in scale))
        speeds = np.concatenate([p.speed(r) for r in recordings])
        return Protocol("speed", rate_scale=p.rate_scale, threshold=float(np.median(speeds)))

    def speed(self, recording):
        return np.max(np.abs(recording.qd) / np.asarray(self.rate_scale), axis=1)

    def held_out(self, recording):
        """Boolean mask of the held-out samples of a recording (fix() first for 'speed')."""
        if self.kind == "speed":
            return self.speed(recording) > self.threshold
        if self.kind == "windows":
            return (np.floor((recording.t - recording.t[0]) / self.window_s).astype(int) % 2) == 1
        return np.zeros(recording.samples, dtype=bool)

    def to_json(self):
        d = {"kind": self.kind, "description": self.describe()}
        if self.kind == "speed":
            d.update({"rate_scale_rad_per_s": list(self.rate_scale), "threshold": self.threshold})
        if self.kind == "windows":
            d["window_s"] = self.window_s
        return d

    @staticmethod
    def from_json(d):
        if d["kind"] == "speed":
            return Protocol("speed", rate_scale=tuple(d["rate_scale_rad_per_s"]), threshold=float(d["threshold"]))
        if d["kind"] == "windows":
            return Protocol("windows", window_s=float(d["window_s"]))
        return Protocol("none")


def inner_validation(speeds, fraction=1.0 / 3.0):
    """Mask of the samples (by speed, of the fitted ones) that choose the regularisation: the
    fastest `fraction` of them."""
    return speeds > np.quantile(speeds, 1.0 - fraction)
