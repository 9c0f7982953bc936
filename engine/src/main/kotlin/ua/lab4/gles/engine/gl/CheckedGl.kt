package ua.lab4.gles.engine.gl

import java.nio.FloatBuffer

/**
 * A [Gl] decorator that calls `glGetError` after every call and throws [GlException] naming the call and the error
 * (libGDX's GL30Interceptor, grafika's checkGlError). Every test renders through it; the app uses it in debug builds.
 * It costs one glGetError per call, so release builds use the bare backend.
 */
@Suppress("TooManyFunctions")
public class CheckedGl(private val gl: Gl) : Gl {
    private fun check(call: String) {
        val error = gl.glGetError()
        if (error != GlConstants.GL_NO_ERROR) throw GlException("$call failed: ${GlConstants.errorName(error)}")
    }

    private inline fun <T> checked(call: String, block: () -> T): T = block().also { check(call) }

    override fun glGetError(): Int = gl.glGetError()
    override fun glGetFloatv(pname: Int, params: FloatArray, offset: Int): Unit =
        checked("glGetFloatv") { gl.glGetFloatv(pname, params, offset) }

    override fun glCreateShader(type: Int): Int = checked("glCreateShader") { gl.glCreateShader(type) }
    override fun glShaderSource(shader: Int, source: String): Unit =
        checked("glShaderSource") { gl.glShaderSource(shader, source) }
    override fun glCompileShader(shader: Int): Unit = checked("glCompileShader") { gl.glCompileShader(shader) }
    override fun glGetShaderi(shader: Int, pname: Int): Int =
        checked("glGetShaderiv") { gl.glGetShaderi(shader, pname) }
    override fun glGetShaderInfoLog(shader: Int): String =
        checked("glGetShaderInfoLog") { gl.glGetShaderInfoLog(shader) }
    override fun glDeleteShader(shader: Int): Unit = checked("glDeleteShader") { gl.glDeleteShader(shader) }

    override fun glCreateProgram(): Int = checked("glCreateProgram") { gl.glCreateProgram() }
    override fun glAttachShader(program: Int, shader: Int): Unit =
        checked("glAttachShader") { gl.glAttachShader(program, shader) }
    override fun glLinkProgram(program: Int): Unit = checked("glLinkProgram") { gl.glLinkProgram(program) }
    override fun glGetProgrami(program: Int, pname: Int): Int =
        checked("glGetProgramiv") { gl.glGetProgrami(program, pname) }
    override fun glGetProgramInfoLog(program: Int): String =
        checked("glGetProgramInfoLog") { gl.glGetProgramInfoLog(program) }
    override fun glUseProgram(program: Int): Unit = checked("glUseProgram") { gl.glUseProgram(program) }
    override fun glDeleteProgram(program: Int): Unit = checked("glDeleteProgram") { gl.glDeleteProgram(program) }
    override fun glGetAttribLocation(program: Int, name: String): Int =
        checked("glGetAttribLocation($name)") { gl.glGetAttribLocation(program, name) }
    override fun glGetUniformLocation(program: Int, name: String): Int =
        checked("glGetUniformLocation($name)") { gl.glGetUniformLocation(program, name) }

    override fun glUniform1f(location: Int, x: Float): Unit = checked("glUniform1f") { gl.glUniform1f(location, x) }
    override fun glUniform3f(location: Int, x: Float, y: Float, z: Float): Unit =
        checked("glUniform3f") { gl.glUniform3f(location, x, y, z) }
    override fun glUniformMatrix3fv(location: Int, value: FloatArray, offset: Int): Unit =
        checked("glUniformMatrix3fv") { gl.glUniformMatrix3fv(location, value, offset) }
    override fun glUniformMatrix4fv(location: Int, value: FloatArray, offset: Int): Unit =
        checked("glUniformMatrix4fv") { gl.glUniformMatrix4fv(location, value, offset) }

    override fun glGenVertexArray(): Int = checked("glGenVertexArrays") { gl.glGenVertexArray() }
    override fun glBindVertexArray(array: Int): Unit = checked("glBindVertexArray") { gl.glBindVertexArray(array) }
    override fun glDeleteVertexArray(array: Int): Unit =
        checked("glDeleteVertexArrays") { gl.glDeleteVertexArray(array) }
    override fun glGenBuffer(): Int = checked("glGenBuffers") { gl.glGenBuffer() }
    override fun glBindBuffer(target: Int, buffer: Int): Unit =
        checked("glBindBuffer") { gl.glBindBuffer(target, buffer) }
    override fun glBufferData(target: Int, data: FloatBuffer, usage: Int): Unit =
        checked("glBufferData") { gl.glBufferData(target, data, usage) }
    override fun glDeleteBuffer(buffer: Int): Unit = checked("glDeleteBuffers") { gl.glDeleteBuffer(buffer) }
    override fun glVertexAttribPointer(
        index: Int,
        size: Int,
        type: Int,
        normalized: Boolean,
        stride: Int,
        offset: Int
    ): Unit =
        checked("glVertexAttribPointer") { gl.glVertexAttribPointer(index, size, type, normalized, stride, offset) }
    override fun glEnableVertexAttribArray(index: Int): Unit =
        checked("glEnableVertexAttribArray") { gl.glEnableVertexAttribArray(index) }

    override fun glViewport(x: Int, y: Int, width: Int, height: Int): Unit =
        checked("glViewport") { gl.glViewport(x, y, width, height) }
    override fun glClearColor(red: Float, green: Float, blue: Float, alpha: Float): Unit =
        checked("glClearColor") { gl.glClearColor(red, green, blue, alpha) }
    override fun glClear(mask: Int): Unit = checked("glClear") { gl.glClear(mask) }
    override fun glEnable(cap: Int): Unit = checked("glEnable") { gl.glEnable(cap) }
    override fun glDisable(cap: Int): Unit = checked("glDisable") { gl.glDisable(cap) }
    override fun glScissor(x: Int, y: Int, width: Int, height: Int): Unit =
        checked("glScissor") { gl.glScissor(x, y, width, height) }
    override fun glFrontFace(mode: Int): Unit = checked("glFrontFace") { gl.glFrontFace(mode) }
    override fun glCullFace(mode: Int): Unit = checked("glCullFace") { gl.glCullFace(mode) }
    override fun glDepthFunc(func: Int): Unit = checked("glDepthFunc") { gl.glDepthFunc(func) }
    override fun glDrawArrays(mode: Int, first: Int, count: Int): Unit =
        checked("glDrawArrays") { gl.glDrawArrays(mode, first, count) }
}
