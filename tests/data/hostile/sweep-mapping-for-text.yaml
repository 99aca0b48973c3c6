campaign: mapping-for-text
base:
  model: {file: ../../../models/mini/mini.urdf}
  pose: {azimuth_deg: 0, elevation_deg: 45}
  duration_s: 1
axes:
  pose.elevation_deg: [30, 40]
