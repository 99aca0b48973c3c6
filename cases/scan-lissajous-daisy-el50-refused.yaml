# The default Lissajous-daisy at centre elevation 50 deg: REFUSED with the
# reference model's axis limits (the XEL rate of 3 deg/s at the centre crossing
# needs 3 / cos 50 = 4.67 deg/s in azimuth > 4.3 deg/s). The message names
# the highest feasible centre elevation (45.76 deg).
name: scan-lissajous-daisy-el50-refused
model: ../models/atlast50/atlast50.urdf
type: scan
settling_s: 7
pose:
  azimuth_deg: 0
  elevation_deg: 50
scan:
  pattern: lissajous_daisy
  feedforward: true
control: ../models/atlast50/control-asbuilt.yaml
