# vpswim workflow: the full figure set of Hewitt & Balmforth (2022) at figure-grade accuracy.
# Rebuild everything with `snakemake -j2`; edit a grid and rerun: only new points are solved.
# Every key, its meaning and its allowed range: src/vpswim/workflow/config.schema.yaml.

method: conic          # cylinder solver: conic (fast) or alg2 (the paper's method)
resolution: default    # coarse | default | paper | integer; failures retry one preset finer
force_law: table       # sweeps use the gathered force table (or newtonian, (2.7), n = 1 only)
table: build           # build: solve the force table; shipped: use the one shipped with vpswim
figures: [2, 3, 4, 5, 6, 7, 8, 9]

grid:                  # the force table: one solve per (n, Bi, delta)
  n: [0.5, 1, 2]
  Bi:                  # Bi = 2^(k/2) from 2^-10 to 2^13: contains 4^-j (fig 2d), 2^(j+n) (figs 8, 9)
    log2_min: -10
    log2_max: 13
    log2_step: 0.5
    extra: []
  delta:               # radians in [0, pi/2]
    zero: true
    window: {min: 1.0e-6, max: 0.2, count: 16}   # log-spaced reorientation window (2.9)
    linear: {count: 9}                            # evenly from the window's top to pi/2
    extra: []
    extra_2delta_over_pi: [0.05, 0.1, 0.5, 0.75]  # the angles of figure 9 (a)-(d)

fields:                # figure 9 (a)-(d): full fields at n = 1, Bi = 1024
  n: 1
  Bi: 1024
  resolution: 96       # a plain 96^2 grid (the table's 40^2 draws jagged yield surfaces)
  two_delta_over_pi: [0.75, 0.5, 0.1, 0.05]

sweeps:                # swimmer sweeps; the names are the figures' data keys sweep_<name>
  sine:                # figures 3, 4, 5, 6
    waveform: sine
    n: [0.5, 1, 2]
    B_s: [1.0e-3, 1.0e-2, 1.0e-1, 1, 10, 100, 1000]
    a:
      log: {min: 1.0e-3, max: 0.5, count: 40}
      linear: {min: 0.01, max: 0.3, count: 59}
      extra: [0.05, 0.1, 0.12, 0.15]
  sawtooth:            # figure 7
    waveform: sawtooth
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_0.01:          # figure 7, sharpness 0.01 (3.14)
    waveform: square
    waveform_params: {sharpness: 0.01}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_1:             # figure 7, sharpness 1 (3.14)
    waveform: square
    waveform_params: {sharpness: 1}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_1.5:           # figure 7, sharpness 1.5 (3.14)
    waveform: square
    waveform_params: {sharpness: 1.5}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_2:             # figure 7, sharpness 2 (3.14)
    waveform: square
    waveform_params: {sharpness: 2}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_2.75:          # figure 7, sharpness 2.75 (3.14)
    waveform: square
    waveform_params: {sharpness: 2.75}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_4:             # figure 7, sharpness 4 (3.14)
    waveform: square
    waveform_params: {sharpness: 4}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}
  square_6:             # figure 7, sharpness 6 (3.14)
    waveform: square
    waveform_params: {sharpness: 6}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 30}, linear: {min: 0.01, max: 0.3, count: 30}, extra: [0.12]}

optimise:              # figure 10: the most efficient symmetric gait per (n, B_s) (beyond the paper)
  n: [0.5, 1, 2]
  B_s: [1.0e-2, 1.0e-1, 1, 10, 100, 1000]
  modes: 8                     # odd harmonics of X = a sum b_j sin(2 pi (2j-1) zeta)
  min_curvature_radius: 2      # smallest radius of curvature, in filament radii
  wavelength_over_radius: 40   # lambda / R (figure 6)
  shapes_B_s: [1.0e-2, 1, 100, 1000]
