# A grid over vehicle masses up to 1e30 kg.
format: pds-study/1
grid:
  vehicle.mass_kg: {values: [7250, 1.0e30]}
