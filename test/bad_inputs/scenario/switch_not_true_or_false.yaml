# A word where the enclosed-air momentum switch (true or false) belongs.
base: ../../../config/v132.yaml
parafoil:
  enclosed_air_momentum: sometimes
