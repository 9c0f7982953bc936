package ua.lab4.gles.engine.testing

import java.nio.FloatBuffer
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants

/**
 * The one [Gl] without a GPU for the tests of every module (engine, app, desktop): plays a working driver (ids
 * from 1 up, shaders compile and link, `vPosition` at attribute 0, every uniform at location 1) and counts calls by
 * name. A test plays a broken driver or shader with [compileStatus], [linkStatus], [uniformLocation] and
 * [nextError] (what the next glGetError answers, once); [pointSizeRange] is what
 * glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE) answers (a phone's 1..1024 unless a test sets another). Counting uses a
 * map of preallocated counters, so it does not allocate per call after the first call of each name.
 */
@Suppress("TooManyFunctions")
public class RecordingGl : Gl {
    public val calls: MutableMap<String, IntArray> = HashMap()
    public var compileStatus: Int = 1
    public var linkStatus: Int = 1
    public var uniformLocation: (String) -> Int = { 1 }
    public var nextError: Int = GlConstants.GL_NO_ERROR
    public val lastClearColor: FloatArray = FloatArray(4)
    public var frontFace: Int = 0
    public var pointSizeRange: FloatArray = floatArrayOf(1f, 1024f)
    private var ids = 0

    private fun rec(name: String) {
        calls.getOrPut(name) { IntArray(1) }[0]++
    }

    private fun newId(call: String): Int {
        rec(call)
        return ++ids
    }

    public fun count(name: String): Int = calls[name]?.get(0) ?: 0
    public fun reset(): Unit = calls.values.forEach { it[0] = 0 }
    public fun total(prefix: String): Int = calls.filterKeys { it.startsWith(prefix) }.values.sumOf { it[0] }

    override fun glGetError(): Int = nextError.also {
        nextError = GlConstants.GL_NO_ERROR
        rec("glGetError")
    }
    override fun glGetFloatv(pname: Int, params: FloatArray, offset: Int) {
        rec("glGetFloatv")
        if (pname == GlConstants.GL_ALIASED_POINT_SIZE_RANGE) pointSizeRange.copyInto(params, offset)
    }
    override fun glCreateShader(type: Int) = newId("glCreateShader")
    override fun glShaderSource(shader: Int, source: String) = rec("glShaderSource")
    override fun glCompileShader(shader: Int) = rec("glCompileShader")
    override fun glGetShaderi(shader: Int, pname: Int) = compileStatus.also { rec("glGetShaderi") }
    override fun glGetShaderInfoLog(
        shader: Int
    ) = "0:12: 'vColour' : undeclared identifier".also { rec("glGetShaderInfoLog") }
    override fun glDeleteShader(shader: Int) = rec("glDeleteShader")
    override fun glCreateProgram() = newId("glCreateProgram")
    override fun glAttachShader(program: Int, shader: Int) = rec("glAttachShader")
    override fun glLinkProgram(program: Int) = rec("glLinkProgram")
    override fun glGetProgrami(program: Int, pname: Int) = linkStatus.also { rec("glGetProgrami") }
    override fun glGetProgramInfoLog(program: Int) = "link error".also { rec("glGetProgramInfoLog") }
    override fun glUseProgram(program: Int) = rec("glUseProgram")
    override fun glDeleteProgram(program: Int) = rec("glDeleteProgram")
    override fun glGetAttribLocation(program: Int, name: String): Int {
        rec("glGetAttribLocation")
        return if (name == "vPosition") 0 else 1
    }
    override fun glGetUniformLocation(
        program: Int,
        name: String
    ) = uniformLocation(name).also { rec("glGetUniformLocation") }
    override fun glUniform1f(location: Int, x: Float) = rec("glUniform1f")
    override fun glUniform3f(location: Int, x: Float, y: Float, z: Float) = rec("glUniform3f")
    override fun glUniformMatrix3fv(location: Int, value: FloatArray, offset: Int) = rec("glUniformMatrix3fv")
    override fun glUniformMatrix4fv(location: Int, value: FloatArray, offset: Int) = rec("glUniformMatrix4fv")
    override fun glGenVertexArray() = newId("glGenVertexArray")
    override fun glBindVertexArray(array: Int) = rec("glBindVertexArray")
    override fun glDeleteVertexArray(array: Int) = rec("glDeleteVertexArray")
    override fun glGenBuffer() = newId("glGenBuffer")
    override fun glBindBuffer(target: Int, buffer: Int) = rec("glBindBuffer")
    override fun glBufferData(target: Int, data: FloatBuffer, usage: Int) = rec("glBufferData")
    override fun glDeleteBuffer(buffer: Int) = rec("glDeleteBuffer")
    override fun glVertexAttribPointer(
        index: Int,
        size: Int,
        type: Int,
        normalized: Boolean,
        stride: Int,
        offset: Int
    ) =
        rec("glVertexAttribPointer")
    override fun glEnableVertexAttribArray(index: Int) = rec("glEnableVertexAttribArray")
    override fun glViewport(x: Int, y: Int, width: Int, height: Int) = rec("glViewport")
    override fun glClearColor(red: Float, green: Float, blue: Float, alpha: Float) {
        rec("glClearColor")
        lastClearColor[0] = red
        lastClearColor[1] = green
        lastClearColor[2] = blue
        lastClearColor[3] = alpha
    }
    override fun glClear(mask: Int) = rec("glClear")
    override fun glEnable(cap: Int) = rec("glEnable")
    override fun glDisable(cap: Int) = rec("glDisable")
    override fun glScissor(x: Int, y: Int, width: Int, height: Int) = rec("glScissor")
    override fun glFrontFace(mode: Int) {
        rec("glFrontFace")
        frontFace = mode
    }
    override fun glCullFace(mode: Int) = rec("glCullFace")
    override fun glDepthFunc(func: Int) = rec("glDepthFunc")
    override fun glDrawArrays(mode: Int, first: Int, count: Int) = rec("glDrawArrays")
}
