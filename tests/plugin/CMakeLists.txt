# out-of-tree plugin test (see README)
