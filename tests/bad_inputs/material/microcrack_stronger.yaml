rock: Sidobre granite
same_mineral_boundary: mineral_row
minerals:
  - name: quartz
    density: 2650 kg/m3
    youngs_modulus: 48.19 GPa
    poisson_ratio: 0.17
    joint:
      tan_phi: 1.746
      cohesion: 126.98 MPa
      tensile_strength: 18.70 MPa
      g_ic: 11.60 N/m
      g_iic: 34.80 N/m
    microcrack:
      tan_phi: 1.746
      cohesion: 200 MPa
      tensile_strength: 0.1870 MPa
      g_ic: 0.116 N/m
      g_iic: 0.348 N/m
  - name: feldspar
    density: 2560 kg/m3
    youngs_modulus: 45.55 GPa
    poisson_ratio: 0.20
    joint:
      tan_phi: 1.1066
      cohesion: 94.45 MPa
      tensile_strength: 16.88 MPa
      g_ic: 5.80 N/m
      g_iic: 17.50 N/m
    microcrack:
      tan_phi: 1.1066
      cohesion: 0.9445 MPa
      tensile_strength: 0.1688 MPa
      g_ic: 0.058 N/m
      g_iic: 0.175 N/m
  - name: biotite
    density: 3050 kg/m3
    youngs_modulus: 23.62 GPa
    poisson_ratio: 0.29
    joint:
      tan_phi: 0.85769
      cohesion: 50.30 MPa
      tensile_strength: 17.56 MPa
      g_ic: 2.10 N/m
      g_iic: 6.30 N/m
    microcrack:
      tan_phi: 0.85769
      cohesion: 0.5030 MPa
      tensile_strength: 0.1756 MPa
      g_ic: 0.021 N/m
      g_iic: 0.063 N/m
pairs:
  - minerals: [quartz, feldspar]
    joint:
      tan_phi: 0.343
      cohesion: 77.50 MPa
      tensile_strength: 6.225 MPa
      g_ic: 3.05 N/m
      g_iic: 18.30 N/m
    microcrack:
      tan_phi: 0.343
      cohesion: 0.7750 MPa
      tensile_strength: 0.1245 MPa
      g_ic: 0.0305 N/m
      g_iic: 0.183 N/m
  - minerals: [quartz, biotite]
    joint:
      tan_phi: 0.318
      cohesion: 62.05 MPa
      tensile_strength: 12.69 MPa
      g_ic: 2.4 N/m
      g_iic: 14.40 N/m
    microcrack:
      tan_phi: 0.318
      cohesion: 0.6205 MPa
      tensile_strength: 0.1269 MPa
      g_ic: 0.024 N/m
      g_iic: 0.144 N/m
  - minerals: [feldspar, biotite]
    joint:
      tan_phi: 0.277
      cohesion: 50.66 MPa
      tensile_strength: 6.025 MPa
      g_ic: 2.40 N/m
      g_iic: 8.30 N/m
    microcrack:
      tan_phi: 0.277
      cohesion: 0.5066 MPa
      tensile_strength: 0.06025 MPa
      g_ic: 0.024 N/m
      g_iic: 0.083 N/m
macro:
  density: 2630 kg/m3
  youngs_modulus: 67.3 GPa
  poisson_ratio: 0.27
  joint:
    tan_phi: 1.08
    cohesion: 22.9 MPa
    tensile_strength: 8.9 MPa
    g_ic: 0.1 N/m
    g_iic: 1 N/m
composition:
  - mineral: feldspar
    fraction: 0.60
    mean_size: 5 mm
    min_size: 2 mm
    max_size: 10 mm
  - mineral: quartz
    fraction: 0.30
    mean_size: 2.5 mm
    min_size: 1 mm
    max_size: 5 mm
  - mineral: biotite
    fraction: 0.10
    mean_size: 1.5 mm
    min_size: 0.5 mm
    max_size: 3 mm
