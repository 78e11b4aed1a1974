# A base scenario that does not exist.
base: no_such_base.yaml
name: orphan
