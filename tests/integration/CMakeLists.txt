# integration tests: run the applications on cases
