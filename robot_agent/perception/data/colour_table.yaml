# Colour table of the robot's vision (docs/perception.md): one Gaussian per class in YUV.
# Written by: colour_calibrate --images 600 --seed 2005 --max-mahalanobis 5
# A YUV cell joins the class of smallest Mahalanobis distance if it is at most max_mahalanobis,
# otherwise it is unknown. covariance_yuv is the 3x3 matrix, row major.
max_mahalanobis: 5.000
classes:
  field_green:
    mean_yuv: [100.032, 104.968, 85.049]
    covariance_yuv: [16.056, 0.021, 0.074, 0.021, 9.061, -0.002, 0.074, -0.002, 9.115]
    samples: 11534814
  white:
    mean_yuv: [230.038, 127.986, 128.047]
    covariance_yuv: [16.073, 0.021, 0.056, 0.021, 9.019, 0.033, 0.056, 0.033, 9.112]
    samples: 323625
  orange:
    mean_yuv: [145.043, 49.924, 205.064]
    covariance_yuv: [15.984, -0.065, 0.046, -0.065, 9.058, -0.003, 0.046, -0.003, 9.165]
    samples: 89274
  pink:
    mean_yuv: [160.021, 144.985, 195.037]
    covariance_yuv: [16.048, -0.013, 0.118, -0.013, 9.035, -0.053, 0.118, -0.053, 9.047]
    samples: 32620
  sky_blue:
    mean_yuv: [130.035, 184.975, 75.045]
    covariance_yuv: [16.063, 0.061, 0.055, 0.061, 9.113, 0.038, 0.055, 0.038, 9.058]
    samples: 139974
  yellow:
    mean_yuv: [205.034, 34.962, 150.051]
    covariance_yuv: [16.044, 0.025, 0.077, 0.025, 9.118, 0.042, 0.077, 0.042, 9.099]
    samples: 238239
  robot_red:
    mean_yuv: [80.009, 103.965, 212.054]
    covariance_yuv: [15.987, -0.040, 0.082, -0.040, 9.192, 0.071, 0.082, 0.071, 9.141]
    samples: 157617
  robot_blue:
    mean_yuv: [45.039, 179.968, 110.039]
    covariance_yuv: [16.075, -0.012, 0.073, -0.012, 9.063, 0.017, 0.073, 0.017, 9.081]
    samples: 156024
  robot_body:
    mean_yuv: [170.030, 139.968, 115.057]
    covariance_yuv: [16.056, 0.031, 0.095, 0.031, 9.092, 0.011, 0.095, 0.011, 9.100]
    samples: 1797831
