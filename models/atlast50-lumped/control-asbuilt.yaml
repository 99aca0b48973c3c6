# The reference controllers AS BUILT (format: docs/control.md): the loops,
# gains, filters and drive stage of control.yaml (the design), identical
# (tests/linear/test_reference_controller.cpp fails if they drift), plus the
# imperfections of a real mount, each an engineering estimate with its
# reasoning below (none is measured data of an existing telescope). The scan
# cases (cases/scan-*.yaml) use this file; the tracking and wind cases use
# control.yaml, because the modal solver (wind sweeps, sensitivity,
# contributions, verify) cannot represent friction, and at a fixed pose the
# axes are at rest, where the regularised friction law is a stiff damper
# (docs/control.md, "Drive non-idealities") rather than a model of stiction.
# What each imperfection costs on the EL 20 scan: docs/scans.md.
#
# Feedforward (both axes):
#  - inertia_error 0.05: the acceleration feedforward's inertia comes from the
#    CAD/FE mass model, good to a few per cent; +5 % (the sign is arbitrary).
#  - latency_s 0.002: the position reference is time-tagged and interpolated
#    by the ACU on time; the rate and acceleration feedforward reach the drive
#    amplifiers one fieldbus cycle (1-2 ms) later, not compensated.
#  - inertia_follows_elevation (azimuth): the ACU knows the commanded
#    elevation and scales the azimuth inertia with it.
# Drives (load-side units, as the model's bs:drive): geared multi-motor
#  drives; the reflected motor inertia (1.08e8 / 5.0e7 kg m^2) is that of
#  8 / 4 servo motors of ~0.5 kg m^2 through a gear ratio of about 5000.
#  - friction: azimuth wheels on the track: rolling resistance f ~ 8e-4 of the
#    3318 t moving mass at the 15 m track radius gives F_c = f m g r = 4e5 N m;
#    elevation: roller bearings and pinion/rack mesh under the ~1700 t
#    elevation assembly, mu_eff ~ 5e-3 at a 1.5 m effective radius: 1.3e5 N m.
#    Both are 1 % of the torque limit. Breakaway 1.25 F_c over a Stribeck
#    velocity of 0.01 deg/s; viscous (grease, seals) about 10 % of F_c at the
#    3 deg/s scan speed limit.
#  - ripple: 1 % of the torque at the 6th harmonic of the motor revolution,
#    6 x 5000 = 30000 cycles per axis revolution (250 Hz at 3 deg/s, 0.35 Hz
#    at the sidereal rate); servo motors of this class ripple 0.5-2 %.
#  - torque_noise_nm: amplifier and current-loop noise, 1e-4 of the torque
#    limit RMS per sample.
# Encoders: absolute ring encoders on the axes with 26 bits per turn
#  (0.019 arcsec counts; the large-telescope class is 26-29 bits), 0.01 arcsec
#  RMS reading noise (interpolation error of a tape/ring scale); the motor
#  encoders through the gears give the velocity feedback, 1e-5 deg/s RMS.
#
# The linear analysis (margins, bode, tune) sees the viscous friction of this
# file exactly and none of the rest: the margins of this file are checked
# against the published targets too (tests/linear/test_reference_controller.cpp).
#
# How the gains below were tuned: the header of control.yaml.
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
      inertia_error: 0.05
      latency_s: 0.002
      inertia_follows_elevation: true
    drive:
      lag_s: 0.003
      delay_s: 0.001
      torque_limit_nm: model
      friction: {coulomb_nm: 4.0e5, breakaway_nm: 5.0e5, stribeck_velocity_deg_s: 0.01,
                 viscous_nm_s_per_rad: 8.0e5}
      ripple:
        - {fraction: 0.01, per_revolution: 30000}
      torque_noise_nm: 4.0e3
    encoder: {bits: 26, noise_arcsec: 0.01, rate_noise_deg_s: 1.0e-5}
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
      inertia_error: 0.05
      latency_s: 0.002
    drive:
      lag_s: 0.003
      delay_s: 0.001
      torque_limit_nm: model
      friction: {coulomb_nm: 1.3e5, breakaway_nm: 1.6e5, stribeck_velocity_deg_s: 0.01,
                 viscous_nm_s_per_rad: 2.5e5}
      ripple:
        - {fraction: 0.01, per_revolution: 30000}
      torque_noise_nm: 1.3e3
    encoder: {bits: 26, noise_arcsec: 0.01, rate_noise_deg_s: 1.0e-5}

