"""cocotb verification of the ikcordic cores (a package so its test files may share names with tests/)."""
