package ua.lab4.gles.engine.gl

/** A GL call failed ([CheckedGl]), or a shader did not compile or link ([ShaderProgram]); the message says which. */
class GlException(message: String) : RuntimeException(message)
