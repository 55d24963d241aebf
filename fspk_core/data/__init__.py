"""Aircraft data and the file reader: what is read from config/ and checked, in SI."""
