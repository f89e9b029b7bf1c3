"""scripts/simulate_table2.py names the lines of the full whirl spectrum from the spectrum itself:
a synthetic whirl of known circular components (radius, signed frequency) sampled as the script
samples the Table 2 case (3 s every 1e-4 s) comes out with each component's radius, direction
and name."""
import os
import sys

import numpy as np

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import simulate_table2 as t2  # noqa: E402

F_LP, F_HP = 50.0, -85.0  # signed spool frequencies (Hz): the HP spool counter-rotates
F_W = -51.7  # a backward whirl on no spool line


def whirl(components, dt=1e-4, seconds=3.0):
    t = np.arange(int(round(seconds / dt))) * dt
    return sum(r * np.exp(2j * np.pi * f * t) for f, r in components), dt


def test_lines_are_named_with_their_direction_and_radius():
    comps = [(F_W, 237e-6), (F_HP, 25e-6), (2 * F_W - F_HP, 14e-6), (2 * F_W, 13e-6), (F_LP, 4e-6)]
    z, dt = whirl(comps)
    freq, amp = t2.full_spectrum(z, dt)
    lines = t2.spectral_lines(freq, amp, F_LP, F_HP)
    res = freq[1] - freq[0]
    assert len(lines) == len(comps)
    # Largest first; each within a bin of its frequency and 3 % of its radius (the Hann window's
    # scalloping loss, 2.6 % at 0.2 bin off a bin centre, the farthest of these lines).
    for (f, m, name), (f_true, r), want in zip(lines, comps, ["fw", "f2", "2fw - f2", "2fw", "f1"]):
        assert abs(f - f_true) <= res, (f, f_true)
        assert abs(m - r) <= 0.03 * r, (m, r)
        assert name == want, (name, want)
    assert t2.describe(lines[0][0], lines[0][2]).startswith("backward whirl at 51.7 Hz (fw")
    assert t2.describe(lines[4][0], lines[4][2]) == "forward whirl at 50.0 Hz (f1)"


def test_a_dominant_spool_line_is_named_as_such():
    z, dt = whirl([(F_LP, 100e-6), (F_HP, 30e-6)])
    freq, amp = t2.full_spectrum(z, dt)
    lines = t2.spectral_lines(freq, amp, F_LP, F_HP)
    assert [name for _, _, name in lines] == ["f1", "f2"]
    assert t2.line_amplitude(freq, amp, F_HP) == lines[1][1]
