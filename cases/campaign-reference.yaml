# The reference analysis of the 50 m telescope (BRIEF.md), as one campaign:
#  - wind-loaded tracking at EL 20, 60 and 90 deg, over the wind classes from
#    3.5 m/s to 19 m/s in 1 m/s classes, five angles of attack, 1000 s blocks
#    (3 x 17 x 5 = 255 cases, 255 000 s simulated);
#  - the fast Lissajous-daisy scan at EL 20, 30 and 45 deg, with and without
#    feedforward (6 cases of the whole 362 s pattern).
# Run:     boresight campaign cases/campaign-reference.yaml --out campaigns/reference
# Cost:    boresight campaign cases/campaign-reference.yaml --dry-run --calibrate 20
# Report:  boresight campaign report campaigns/reference --out campaigns/reference/report
# Format:  docs/campaigns.md. The wind: and scan: keys are those of the wind
# and scan sections of a case file (docs/wind-data.md, docs/scans.md).
campaign: reference
description: >-
  Reference analysis: wind-loaded tracking at EL 20/60/90 deg over the wind classes
  3.5..19 m/s and angles of attack 0..180 deg (1000 s blocks), and the Lissajous-daisy
  fast scan at EL 20/30/45 deg with and without feedforward.
base:
  model: ../models/atlast50/atlast50.urdf
  pose: {azimuth_deg: 0, elevation_deg: 20}
  output: {frames_hz: 0}          # no body coordinates for rendering: rerun one case with `boresight run` for that
estimate:
  real_time_factor: 20            # stated: tracking on the reference model runs at ~20-30x real time
sweeps:
  - name: wind
    base:
      type: tracking
      duration_s: 1000
      settling_s: 20
      wind:
        source: synthetic
        speed_ms: 9
        angle_of_attack_deg: 0
        spectrum: kaimal
    axes:
      pose.elevation_deg: [20, 60, 90]
      wind.speed_ms: [3.5, {start: 4, stop: 19, step: 1}]   # 3.5, 4, 5, ..., 19: includes the budget speeds 3.5, 9, 15
      wind.angle_of_attack_deg: [0, 45, 90, 135, 180]
    case_name: "wind-el{pose.elevation_deg}-v{wind.speed_ms}-aoa{wind.angle_of_attack_deg}"
  - name: scan
    base:
      type: scan
      # no duration_s: the run lasts the whole pattern (12 repetitions of 29.62 s plus two 6.56 s ramps, 362 s)
      settling_s: 7                 # statistics after the ramp-in (6.56 s), as cases/scan-lissajous-daisy-el20.yaml and `scan sweep`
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
      pose.elevation_deg: [20, 30, 45]
      scan.feedforward: [false, true]
    case_name: "scan-daisy-el{pose.elevation_deg}-ff{scan.feedforward}"
