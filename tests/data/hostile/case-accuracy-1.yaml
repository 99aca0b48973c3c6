model: ../../../models/mini/mini.urdf
pose: {azimuth_deg: 0, elevation_deg: 45}
duration_s: 1
integrator: {accuracy: 1}
