$schema: "https://json-schema.org/draft/2020-12/schema"
title: vpswim workflow configuration
description: >
  Grids of the cylinder force table (n, Bi, delta), the fields of figure 9, the swimmer
  sweeps and the figures to draw. Validated by vpswim.workflow.config.check_config (one-line
  messages naming the key, its value and its range; NaN and infinities refused wherever a
  number is expected) and by snakemake.utils.validate in the Snakefile.
type: object
additionalProperties: false
required: [grid, fields, sweeps]

$defs:
  power_index:
    description: Power-law index n (A4); solve_cylinder accepts 0.2 <= n <= 3.
    type: number
    minimum: 0.2
    maximum: 3
  bingham:
    description: Cylinder Bingham number Bi (2.6).
    type: number
    exclusiveMinimum: 0
    maximum: 65536
  swimmer_bingham:
    description: Swimmer Bingham number B_s (2.11).
    type: number
    minimum: 0
    maximum: 1.0e+6
  base_resolution:
    description: >
      An integer base resolution (k x k cells for conic, k radial cells for alg2); the
      upper bound keeps one solve within about 1.5 GB of memory (conic, n = 1, at 64: 0.16 GB,
      128: 0.39 GB, 256: 1.4 GB peak resident; 4096 ran out of memory).
    type: integer
    minimum: 4
    maximum: 256
  amplitude:
    description: A positive amplitude or value of a log/linear range.
    type: number
    exclusiveMinimum: 0
    maximum: 2
  log_range:
    description: count values spaced geometrically from min to max (both included).
    type: object
    additionalProperties: false
    required: [min, max, count]
    properties:
      min: {$ref: "#/$defs/amplitude"}
      max: {$ref: "#/$defs/amplitude"}
      count: {type: integer, minimum: 1, maximum: 2000}
  linear_range:
    description: count values spaced evenly from min to max (both included).
    type: object
    additionalProperties: false
    required: [min, max, count]
    properties:
      min: {$ref: "#/$defs/amplitude"}
      max: {$ref: "#/$defs/amplitude"}
      count: {type: integer, minimum: 1, maximum: 2000}
  n_list:
    description: Power-law indices n.
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/power_index"}
  sweep:
    description: One swimmer sweep; its name is the figure data key sweep_<name>.
    type: object
    additionalProperties: false
    required: [waveform, n, B_s, a]
    properties:
      waveform:
        description: Waveform name known to vpswim.waveforms (sine, sawtooth, square, ...).
        type: string
        pattern: "^[a-z][a-z0-9_]*$"
      waveform_params:
        description: Keyword arguments of the waveform (e.g. the sharpness of the square wave).
        type: object
        default: {}
      n: {$ref: "#/$defs/n_list"}
      B_s:
        description: Swimmer Bingham numbers B_s (2.11).
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/swimmer_bingham"}
      a:
        description: Amplitudes a, the union of a log range, a linear range and extra values.
        type: object
        additionalProperties: false
        properties:
          log: {$ref: "#/$defs/log_range"}
          linear: {$ref: "#/$defs/linear_range"}
          extra:
            type: array
            items: {$ref: "#/$defs/amplitude"}
            default: []

properties:
  method:
    description: Cylinder solver, a method of vpswim.solve_cylinder.
    enum: [conic, alg2]
    default: conic
  resolution:
    description: >
      Solver resolution preset (coarse, default, paper) or an integer base resolution. A point
      that does not converge is re-solved once at the next finer preset.
    anyOf:
      - enum: [coarse, default, paper]
      - {$ref: "#/$defs/base_resolution"}
    default: default
  table:
    description: >
      Where results/table.nc comes from: build (solve every point of grid, then gather) or
      shipped (the table shipped with vpswim, vpswim.shipped: no solves; grid is unused).
    enum: [build, shipped]
    default: build
  force_law:
    description: Force law of the sweeps, the gathered table or Newtonian (2.7).
    enum: [table, newtonian]
    default: table
  figures:
    description: Figure numbers to draw (the final targets).
    type: array
    uniqueItems: true
    items: {type: integer, minimum: 2, maximum: 9}
    default: [2, 3, 4, 5, 6, 7, 8, 9]
  figure_options:
    description: Per-figure options passed to make(data, config), e.g. fig9 {extent 4}.
    type: object
    propertyNames: {pattern: "^fig[2-9]$"}
    additionalProperties: {type: object}
    default: {}

  grid:
    description: The (n, Bi, delta) points of the force table; one solve job per point.
    type: object
    additionalProperties: false
    required: [n, Bi, delta]
    properties:
      n: {$ref: "#/$defs/n_list"}
      Bi:
        description: Bi = 2^(log2_min + k log2_step) up to 2^log2_max, plus extra values.
        type: object
        additionalProperties: false
        required: [log2_min, log2_max, log2_step]
        properties:
          log2_min: {type: number, minimum: -20, maximum: 16}
          log2_max: {type: number, minimum: -20, maximum: 16}
          log2_step: {type: number, exclusiveMinimum: 0, maximum: 36}
          extra:
            type: array
            items: {$ref: "#/$defs/bingham"}
            default: []
      delta:
        description: >
          Motion angles in [0, pi/2]: 0 (if zero), a log-spaced reorientation window, linear
          points from the window's top to pi/2 (the top excluded, pi/2 included), extra angles
          in radians and extra angles as fractions 2 delta / pi.
        type: object
        additionalProperties: false
        required: [window, linear]
        properties:
          zero: {type: boolean, default: true}
          window:
            type: object
            additionalProperties: false
            required: [min, max, count]
            properties:
              min: {type: number, exclusiveMinimum: 0, maximum: 1.5}
              max: {type: number, exclusiveMinimum: 0, maximum: 1.5}
              count: {type: integer, minimum: 1, maximum: 1000}
          linear:
            type: object
            additionalProperties: false
            required: [count]
            properties:
              count: {type: integer, minimum: 0, maximum: 1000}
          extra:
            type: array
            items: {type: number, minimum: 0, maximum: 1.5707963267948966}
            default: []
          extra_2delta_over_pi:
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            default: []

  fields:
    description: >
      Full-field solves for figure 9, one per value of 2 delta / pi, at one (n, Bi); each is
      written to results/fields/<name>.nc.
    type: object
    additionalProperties: false
    required: [n, Bi, two_delta_over_pi]
    properties:
      n: {$ref: "#/$defs/power_index"}
      Bi: {$ref: "#/$defs/bingham"}
      resolution:
        description: >
          Solver resolution of the field solves (default: resolution); a finer grid than the
          table's draws smoother fields and yield surfaces in figure 9 (a)-(d).
        anyOf:
          - enum: [coarse, default, paper]
          - {$ref: "#/$defs/base_resolution"}
      two_delta_over_pi:
        type: array
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 1}

  sweeps:
    description: Swimmer sweeps by name (letters, digits, '_', '.', '-').
    type: object
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_.-]*$"}
    additionalProperties: {$ref: "#/$defs/sweep"}

  optimise:
    description: >
      The most efficient symmetric Fourier gait per (n, B_s) (vpswim.optimise), one job each,
      written to results/optimise/n<n>_Bs<B_s>.nc; figure 10 draws them. Omit to skip.
      (Every number here also rejects NaN: "not" a number in the empty range (0, 0).)
    type: object
    additionalProperties: false
    required: [n, B_s]
    properties:
      n:
        description: Power-law indices n, each a row of grid.n.
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0.2, maximum: 3,
                not: {exclusiveMinimum: 0, exclusiveMaximum: 0}}
      B_s:
        description: Swimmer Bingham numbers B_s (2.11).
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 1.0e+6,
                not: {exclusiveMinimum: 0, exclusiveMaximum: 0}}
      modes:
        description: Odd harmonics M of the gait X = a sum_j b_j sin(2 pi (2j-1) zeta).
        type: integer
        minimum: 1
        maximum: 32
        default: 8
      min_curvature_radius:
        description: Smallest radius of curvature of the centreline, in filament radii (0 = none).
        type: number
        minimum: 0
        maximum: 1000
        not: {exclusiveMinimum: 0, exclusiveMaximum: 0}
        default: 2
      wavelength_over_radius:
        description: lambda / R, the scale of min_curvature_radius (figure 6 uses 40).
        type: number
        exclusiveMinimum: 1
        maximum: 1.0e+6
        not: {exclusiveMinimum: 0, exclusiveMaximum: 0}
        default: 40
      shapes_B_s:
        description: The B_s (of B_s) whose optimal gaits figure 10(b) draws (default all).
        type: array
        items: {type: number, minimum: 0, maximum: 1.0e+6,
                not: {exclusiveMinimum: 0, exclusiveMaximum: 0}}
        default: []
