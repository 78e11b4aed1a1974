# The study model's scale on Lissaman and Brown's apparent-mass tensor (effects.apparent_mass.k),
# from none to 1.2 x their values, everything else as shipped (k = 0.35). Run on each study drop
# by scripts/make_study_tensor_figure.sh, which draws where each drop settles against k
# (doc/study_model.md).
format: pds-study/1
name: study_tensor_scale
grid:
  effects.apparent_mass.k: {from: 0.0, to: 1.2, steps: 49}
record: [settled_alpha, trim, min_alpha, diverged]
