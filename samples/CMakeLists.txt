# samples/: the synthetic aerial city generator.
