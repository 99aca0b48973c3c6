model: ../../../models/mini/mini.urdf
pose: {azimuth_deg: 0, elevation_deg: 45}
duration_s: 1
overrides:
  - "link[bus]/inertial/mass@value=2e3"
  - "link[bus]/inertial/mass@value=1e308"
