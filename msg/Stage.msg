# One stage of the canopy's staged opening (the study's S': a linear area ramp, then hold).
float64 start_s      # sim time the stage begins to inflate (fire time once it has fired)
float64 area_m2      # area reached at the end of this stage's inflation
float64 inflate_s    # duration of the linear ramp
