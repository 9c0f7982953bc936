package ua.lab4.gles.engine.gl

/** A GL call failed ([CheckedGl]); the message names the call and the error. */
public open class GlException(message: String) : RuntimeException(message)

/** A shader file is missing, or did not compile or link ([ShaderProgram]); the message has the driver's log. */
internal class ShaderBuildException(message: String) : GlException(message)
