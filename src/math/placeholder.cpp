// Replaced as src/math gains its sources.
