# A reduced reference campaign that finishes in a few minutes on 2 cores:
#  - wind-loaded tracking at EL 20/60/90 deg, at the three budget speeds
#    3.5/9/15 m/s, angles of attack 0 and 90 deg, 30 s each (18 cases);
#  - the first 60 s of the Lissajous-daisy scan at EL 20 deg without and with
#    feedforward (2 cases).
# Run:     boresight campaign cases/campaign-reduced.yaml --out campaigns/reduced
# Report:  boresight campaign report campaigns/reduced --out campaigns/reduced/report
# The same structure as cases/campaign-reference.yaml (docs/campaigns.md).
campaign: reduced
description: >-
  Reduced reference campaign: tracking in wind at EL 20/60/90 deg, 3.5/9/15 m/s, angles
  of attack 0/90 deg (30 s each), and 60 s of the Lissajous-daisy scan at EL 20 deg
  with and without feedforward.
base:
  model: ../models/atlast50/atlast50.urdf
  pose: {azimuth_deg: 0, elevation_deg: 20}
  output: {frames_hz: 0}
estimate:
  real_time_factor: 20
sweeps:
  - name: wind
    base:
      type: tracking
      duration_s: 30
      settling_s: 5
      wind:
        source: synthetic
        speed_ms: 9
        angle_of_attack_deg: 0
        spectrum: kaimal
    axes:
      pose.elevation_deg: [20, 60, 90]
      wind.speed_ms: [3.5, 9, 15]
      wind.angle_of_attack_deg: [0, 90]
    case_name: "wind-el{pose.elevation_deg}-v{wind.speed_ms}-aoa{wind.angle_of_attack_deg}"
  - name: scan
    base:
      type: scan
      duration_s: 60
      settling_s: 7                 # statistics after the ramp-in (6.56 s)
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
        limits: {speed_deg_s: 3, acceleration_deg_s2: 1}
        feedforward: false
    axes:
      pose.elevation_deg: [20]
      scan.feedforward: [false, true]
    case_name: "scan-daisy-el{pose.elevation_deg}-ff{scan.feedforward}"
