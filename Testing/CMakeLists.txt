# integration tests (CLI, downstream) 
