# Neither a default nor any coefficient.
format: pds-fit-bounds/1
