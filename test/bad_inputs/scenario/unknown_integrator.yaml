# An integrator method CVODE does not offer here.
base: ../../../config/v132.yaml
integrator:
  method: rk4
