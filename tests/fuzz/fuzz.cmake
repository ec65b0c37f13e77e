# filled by the fuzzing work
