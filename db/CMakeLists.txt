# filled in by the db work
