# As scm_50x50.yaml on a 1 cm grid (5000 x 5000 divisions, 25 million
# nodes of which only the touched ones are stored): the resolution at which
# the soil, not the vehicle's kernel step, is the bulk of a step (issue 14,
# item 7: the two-thread speed-up, bench/scm_parallel.sh).
Name: SCM soil 50 m x 50 m at 1 cm
Type: Terrain
Template: SCMTerrain

Patch dimensions:
  Length: 50      # m, along x
  Width: 50       # m, along y
Grid spacing: 0.01   # m

Soil parameters:
  Bekker Kphi: 2.0e+6              # Pa/m^n
  Bekker Kc: 0                     # Pa/m^(n-1)
  Bekker n exponent: 1.1
  Mohr cohesive limit: 0           # Pa
  Mohr friction limit: 30          # deg
  Janosi shear coefficient: 0.01   # m
  Elastic stiffness: 2.0e+8        # Pa/m
  Damping: 3.0e+4                  # Pa s/m

# threads for the soil (0: all cores, or `motive run --threads N`); MOTIVE_SCM_THREADS overrides
Threads: 0

Output:
  # relative to the working folder: out/hmmwv_scm_1cm_sinkage.csv (the grid), _sinkage,
  # _height, _pressure and _footprint .png and the .svg overviews with colour bars
  Prefix: out/hmmwv_scm_1cm
