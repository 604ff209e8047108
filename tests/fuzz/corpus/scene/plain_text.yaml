Hello, this is a text file and not a scene.
