# A negative relative half-width.
format: pds-fit-bounds/1
default: {relative: -0.3}
