# Cascaded main-axis controllers of the 50 m reference model (format: docs/control.md).
#
# Sampled at 200 Hz: the position loops of large telescopes run at 100-200 Hz
# (the ZOH, half a sample, and the 1 ms computation delay cost 2.0 deg of
# phase at the 1.6 Hz position bandwidth, 0.8 deg at the 0.64 Hz crossover),
# and every controller sample ends an integrator step, so the rate also sets
# the simulation speed (docs/performance.md).
# Drive stage: current-loop lag 3 ms, computation/transport delay 1 ms.
#
# Gains from `boresight tune` against the published targets (BRIEF.md), averaged over EL 20/60/90:
# boresight tune az: targets bandwidth 1.57 Hz, phase margin 73.2 deg, gain margin 12.1 dB (136 evaluations)
#   at EL 20 deg: bandwidth 1.587 Hz, phase margin 72.90 deg, gain margin 12.12 dB
#   at EL 60 deg: bandwidth 1.571 Hz, phase margin 73.18 deg, gain margin 12.24 dB
#   at EL 90 deg: bandwidth 1.552 Hz, phase margin 73.43 deg, gain margin 12.36 dB
# boresight tune el: targets bandwidth 1.18 Hz, phase margin 62.6 deg, gain margin 25.4 dB (92 evaluations)
#   at EL 20 deg: bandwidth 1.180 Hz, phase margin 62.47 deg, gain margin 25.97 dB
#   at EL 60 deg: bandwidth 1.180 Hz, phase margin 62.47 deg, gain margin 25.31 dB
#   at EL 90 deg: bandwidth 1.180 Hz, phase margin 62.47 deg, gain margin 25.15 dB
#   all targets met within tolerance (10 %, 5 deg, 2 dB)
# EL velocity ki 1.5 1/s (PI corner 0.24 Hz, 1/8 of the 2 Hz velocity-loop crossover); the tune
# started from the previous EL gains (ki 5 1/s, which capped the gain margin at 20.4 dB):
# see models/atlast50/README.md, "Controller".
sample_rate_hz: 200
axes:
  az:
    position:
      kp: 3.2395537        # 1/s
      ki: 2.0627469        # 1/s^2
    velocity:
      kp: 9.3097133e+09        # N m s/rad
      ki: 5        # 1/s
    feedforward:
      velocity: 0
      acceleration: 0
      inertia_kgm2: auto
    drive:
      lag_s: 0.003
      delay_s: 0.001
      torque_limit_nm: model
  el:
    position:
      kp: 4.123344        # 1/s
      ki: 2.2069157        # 1/s^2
    velocity:
      kp: 3.7856691e+09        # N m s/rad
      ki: 1.5        # 1/s
    feedforward:
      velocity: 0
      acceleration: 0
      inertia_kgm2: auto
    drive:
      lag_s: 0.003
      delay_s: 0.001
      torque_limit_nm: model

