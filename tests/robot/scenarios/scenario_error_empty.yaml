# nothing here: a scenario file given on purpose must say something
