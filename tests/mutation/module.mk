# tests/mutation: mutation testing of lib/coneatt and the frame codec lib/coneatt_can (tools/mutate).
# Mutants are built and run in a copy of the tree under build/mutation/tree (the real sources are
# never edited); report in build/mutation/report.json, survivors in build/mutation/survivors.txt.
# `make test` runs only the smoke (tests/py/test_mutation.py: 3 known kills + 1 equivalent mutant).
MUTATION_MAX  ?= 60
MUTATION_SEED ?= 1
MUTATION_BUDGET ?= 0
.PHONY: mutation mutation-full
mutation: unit-tests  ## mutation score of the library + codec: MUTATION_MAX mutants (0 = all), seed MUTATION_SEED, no new mutant after MUTATION_BUDGET s (0 = no limit)
	nice tools/mutate --max '$(MUTATION_MAX)' --seed '$(MUTATION_SEED)' --budget '$(MUTATION_BUDGET)'
mutation-full: unit-tests  ## every mutant of lib/coneatt + lib/coneatt_can (about 3,100: hours)
	nice tools/mutate --max 0 --seed '$(MUTATION_SEED)'
