"""Study: the default active-gear designs as they would be built (README, "Controllers that can be built").

Run with ``python benchmarks/study_buildable.py`` (a few minutes). For every
default design (skyhook, LQR, LQG, and H2 and H-infinity on the generalized
plant with the actuator, the roll-off weight and a 1.5 ms computation delay)
it prints

(and H2 and H-infinity again with the slowly varying load, ``Load()``)
- the seat a_w (ISO 2631-1 Wk) on the ISO 8608 class C runway at 10 m/s, 30 s,
  continuous and run at 1 kHz with one sample of delay (the plant discretised
  exactly), and the largest |z| of the sampled loop;
- the multiloop disk margin at the plant input of the sampled loop (alpha,
  the gain interval in dB and the phase margin it guarantees);
- the sampled loop over the parameter box k_fs 25-45 kN/m, m_h 4-7 kg, m_f
  +-15 %, strut damping c_ll, c_lr, c_ln x0.7-1.3 (vertices and a 3-level
  grid): stable points and the worst seat a_w;
- the seat a_w on the nonlinear plant (oleo laws, 30 kN force limit, 10 ms
  actuator lag) on the same runway, sampled designs in the hybrid loop.

It is a script, not a test: it reports, and asserts nothing.
"""

from __future__ import annotations

import math
import time
import warnings

from aircraft_ss import paper_model
from aircraft_ss.active import (
    compare,
    lqg_design,
    lqr_design,
    rough_run,
    skyhook_design,
)
from aircraft_ss.active.conventions import loop_margins
from aircraft_ss.active.implementation import Actuator, Load, Rolloff
from aircraft_ss.active.robust import generalized_plant, h2_design, hinf_design
from aircraft_ss.active.sampled import discretize
from aircraft_ss.active.uncertainty import parameter_box, robustness_study
from aircraft_ss.excitation.profiles import iso8608
from aircraft_ss.nonlinear.closedloop import compare_nonlinear
from aircraft_ss.nonlinear.plant import ground_plant


def main():
    warnings.simplefilter("ignore")
    t0 = time.perf_counter()
    model = paper_model()
    P = generalized_plant(model, actuator=Actuator(), rolloff=Rolloff(), delay=1.5e-3)
    PL = generalized_plant(model, actuator=Actuator(), rolloff=Rolloff(), delay=1.5e-3, load=Load())
    cont = [skyhook_design(model), lqr_design(model), lqg_design(model),
            h2_design(P).design, hinf_design(P).design,
            h2_design(PL, name="h2_load").design, hinf_design(PL, name="hinf_load").design]
    samp = [discretize(d, 1000.0, delay=1) for d in cont]
    runs = [rough_run(model, "C", speed=10.0, duration=30.0, dt=1e-3)]
    cmp = compare(model, cont + samp, runs)
    m_f = model.description.value("bodies.y_f.mass")
    box = parameter_box(model, {"k_fs": (25e3, 45e3), "m_h": (4.0, 7.0),
                                "m_f": (0.85 * m_f, 1.15 * m_f),
                                "strut_c": (0.7, 1.3, ("c_ll", "c_lr", "c_ln"))})
    gp = ground_plant(model)
    profile = iso8608("C", 10.0 * 30.0 + 1.0, seed=8608)
    nl = compare_nonlinear(gp, samp, profile, 10.0, 30.0, dt=1e-3)
    print(f"passive: linear {cmp.value('iso8608_C', 'passive', 'seat_a_w'):.3f} m/s^2, "
          f"nonlinear {nl.passive_nonlinear:.3f} m/s^2")
    head = ("design", "a_w cont", "a_w 1 kHz", "change %", "max |z|", "disk alpha",
            "gain dB", "phase deg", "box stable", "worst a_w", "a_w nonlinear", "red. nl %")
    print(" | ".join(head))
    for i, (c, s) in enumerate(zip(cont, samp)):
        a = cmp.value("iso8608_C", c.name, "seat_a_w")
        b = cmp.value("iso8608_C", s.name, "seat_a_w")
        disk, _, _ = loop_margins(s)
        r = robustness_study(s, box)
        worst = r.a_w[r.worst]
        lo, hi = disk.multiloop_gain_margin
        print(" | ".join([c.name, f"{a:.3f}", f"{b:.3f}", f"{100 * (b / a - 1):+.1f}",
                          f"{abs(s.poles()).max():.5f}", f"{disk.multiloop_alpha:.3f}",
                          f"{20 * math.log10(max(lo, 1e-300)):+.2f}/{20 * math.log10(hi):+.2f}",
                          f"{disk.multiloop_phase_margin:.1f}",
                          f"{int(r.stable.sum())}/{r.stable.size}",
                          "unstable" if not r.stable.all() else f"{worst:.3f}",
                          f"{nl.nonlinear[i]:.3f}",
                          f"{100 * (1 - nl.nonlinear[i] / nl.passive_nonlinear):.1f}"]), flush=True)
    print(f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
