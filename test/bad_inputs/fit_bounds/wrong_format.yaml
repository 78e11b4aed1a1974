# A bounds format version that does not exist.
format: pds-fit-bounds/2
default: {relative: 0.3, absolute_min: 0.05}
