# glskin_viewer: the interactive viewer (to be written)
