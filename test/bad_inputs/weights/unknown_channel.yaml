# A channel name with a typo.
weights:
  pitchh: 2.0
