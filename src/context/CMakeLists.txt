# glskin_context: to be written
