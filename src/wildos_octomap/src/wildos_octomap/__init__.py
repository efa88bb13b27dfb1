"""The dense-versus-sparse comparison (dense_vs_sparse) of OctoMap and WildOS missions."""
