# Fast-scan case: the default Lissajous-daisy at centre elevation 45 deg.
# `boresight run` simulates it (no wind, duration = the scan);
# `boresight scan preview` plots the pattern and axis profiles without simulating.
# The mount as built: velocity and acceleration feedforward with the
# imperfections, friction, ripple, noise and encoders of
# models/atlast50/control-asbuilt.yaml (the same loops as control.yaml).
# Without the `control:` line the ideal mount of control.yaml (next to the
# model) runs it; `feedforward: false` leaves the scan to the position loops
# alone (docs/scans.md, "What the servo non-idealities do").
name: scan-lissajous-daisy-el45
model: ../models/atlast50/atlast50.urdf
type: scan
settling_s: 7
pose:
  azimuth_deg: 0
  elevation_deg: 45
scan:
  pattern: lissajous_daisy
  amplitude_xel_deg: 5
  amplitude_el_deg: 10
  frequency_xel: 2
  frequency_el: 1
  phase_deg: 0
  precession_deg: 15
  repetitions: 12
  ramp_s: auto
  limits:
    speed_deg_s: 3
    acceleration_deg_s2: 1
  feedforward: true
control: ../models/atlast50/control-asbuilt.yaml
