# CI smoke run of the whole DAG: `snakemake -j2 --configfile config/coarse.yaml` (a few
# minutes on 2 cores). It replaces config.yaml entirely; the figures are drawn from few points.

method: conic
resolution: coarse
force_law: table
figures: [2, 3, 4, 5, 6, 7, 8, 9]

grid:
  n: [0.5, 1, 2]
  Bi: {log2_min: -4, log2_max: 6.5, log2_step: 3.5}    # 2^-4, 2^-0.5, 2^3, 2^6.5
  delta:
    zero: true
    window: {min: 1.0e-4, max: 0.1, count: 3}
    linear: {count: 2}
    extra_2delta_over_pi: []

fields:
  n: 1
  Bi: 64
  two_delta_over_pi: [0.5, 0.05]

sweeps:
  sine:
    waveform: sine
    n: [0.5, 1, 2]
    B_s: [1.0e-3, 1, 1000]
    a: {log: {min: 1.0e-3, max: 0.5, count: 6}, extra: [0.05, 0.1, 0.15]}
  sawtooth:
    waveform: sawtooth
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-2, max: 0.5, count: 5}}
  square_0.01:
    waveform: square
    waveform_params: {sharpness: 0.01}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-2, max: 0.5, count: 5}}
  square_4:
    waveform: square
    waveform_params: {sharpness: 4}
    n: [1]
    B_s: [5, 50, 1000]
    a: {log: {min: 1.0e-2, max: 0.5, count: 5}}

optimise:              # one cheap job (one mode: the sinusoid and its amplitude): figure 10 end to end
  n: [1]
  B_s: [1000]
  modes: 1
