# Wind-loaded tracking at EL 20 deg: synthetic Kaimal wind whose RMS
# horizontal speed is 15 m/s (the 5.5 arcsec budget class), blowing into the
# aperture (angle of attack 0).
name: wind-el20-15ms
model: ../models/atlast50/atlast50.urdf
type: tracking
pose: {azimuth_deg: 0, elevation_deg: 20}
duration_s: 120
settling_s: 20
seed: 1
wind:
  source: synthetic
  speed_ms: 15
  spectrum: kaimal
  angle_of_attack_deg: 0
