model: ../../../models/mini/mini.urdf
pose: {azimuth_deg: 1e308, elevation_deg: 45}
duration_s: 1
