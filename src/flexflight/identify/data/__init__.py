"""Flight data before estimation: preprocessing, data compatibility (flight-path
reconstruction) and input design."""
