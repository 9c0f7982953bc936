package ua.lab4.gles.engine.gl

import ua.lab4.gles.engine.gl.GlConstants.GL_COMPILE_STATUS
import ua.lab4.gles.engine.gl.GlConstants.GL_FRAGMENT_SHADER
import ua.lab4.gles.engine.gl.GlConstants.GL_LINK_STATUS
import ua.lab4.gles.engine.gl.GlConstants.GL_VERTEX_SHADER

/**
 * A linked GL program. Attribute and uniform locations are looked up ONCE, here, right after linking:
 * a compile or link failure, an attribute that is not at its fixed location, or a uniform the code will set but
 * the shader lacks (or optimised away) throws [GlException] with the file names and the driver's info log,
 * instead of a silent -1 every frame. GL thread only; [close] deletes the program.
 */
public class ShaderProgram private constructor(
    private val gl: Gl,
    /** An already compiled vertex shader (shared by several programs), or null to compile [vertex] here. */
    sharedVertex: Int?,
    vertex: ShaderSource,
    /** An already compiled fragment shader (shared), or null to compile [fragment] here. */
    sharedFragment: Int?,
    fragment: ShaderSource,
    /** Attribute name -> the location the shader declares with `layout(location = N)`. */
    attributes: Map<String, Int>,
    /** Every uniform the code sets on this program. */
    uniforms: Collection<String>
) : AutoCloseable {
    /** Compiles [vertex] and [fragment] for this program alone. */
    public constructor(
        gl: Gl,
        vertex: ShaderSource,
        fragment: ShaderSource,
        attributes: Map<String, Int>,
        uniforms: Collection<String>
    ) : this(gl, null, vertex, null, fragment, attributes, uniforms)

    /** Links the already compiled, shared [vertex] (its owner deletes it) with [fragment], compiled here. */
    internal constructor(
        gl: Gl,
        vertex: CompiledShader,
        fragment: ShaderSource,
        attributes: Map<String, Int>,
        uniforms: Collection<String>
    ) : this(gl, vertex.id, vertex.source, null, fragment, attributes, uniforms)

    /** Links the already compiled, shared [vertex] and [fragment] (their owner deletes them). */
    internal constructor(
        gl: Gl,
        vertex: CompiledShader,
        fragment: CompiledShader,
        attributes: Map<String, Int>,
        uniforms: Collection<String>
    ) : this(gl, vertex.id, vertex.source, fragment.id, fragment.source, attributes, uniforms)

    /** The GL program id. */
    public val id: Int
    private val uniformLocations: Map<String, Int>
    private val label = "$vertex + $fragment"

    init {
        val vs = sharedVertex ?: compile(gl, GL_VERTEX_SHADER, vertex)
        val fs = try {
            sharedFragment ?: compile(gl, GL_FRAGMENT_SHADER, fragment)
        } catch (e: GlException) {
            if (sharedVertex == null) gl.glDeleteShader(vs)
            throw e
        }
        id = gl.glCreateProgram()
        gl.glAttachShader(id, vs)
        gl.glAttachShader(id, fs)
        gl.glLinkProgram(id)
        if (sharedVertex == null) gl.glDeleteShader(vs)
        if (sharedFragment == null) gl.glDeleteShader(fs)
        try {
            if (gl.glGetProgrami(id, GL_LINK_STATUS) == 0) {
                throw ShaderBuildException("$label did not link: ${gl.glGetProgramInfoLog(id).trim()}")
            }
            for ((name, expected) in attributes) {
                val actual = gl.glGetAttribLocation(id, name)
                if (actual != expected) {
                    throw ShaderBuildException("$label: attribute $name is at location $actual, expected $expected")
                }
            }
            uniformLocations = uniforms.associateWith { name ->
                gl.glGetUniformLocation(id, name).also {
                    if (it <
                        0
                    ) {
                        throw ShaderBuildException(
                            "$label: uniform $name is set by the code but not used by the shader"
                        )
                    }
                }
            }
        } catch (e: GlException) {
            gl.glDeleteProgram(id)
            throw e
        }
    }

    internal companion object {
        /** Compiles [source] as a [type] shader; throws ShaderBuildException with the driver's log. */
        fun compile(gl: Gl, type: Int, source: ShaderSource): Int {
            val shader = gl.glCreateShader(type)
            gl.glShaderSource(shader, source.text)
            gl.glCompileShader(shader)
            if (gl.glGetShaderi(shader, GL_COMPILE_STATUS) == 0) {
                val log = gl.glGetShaderInfoLog(shader).trim()
                gl.glDeleteShader(shader)
                throw ShaderBuildException("$source did not compile: $log")
            }
            return shader
        }
    }

    /** The location of [name], looked up at link time. Asking for a uniform not declared up front is a bug. */
    public fun uniform(name: String): Int =
        uniformLocations[name] ?: throw IllegalArgumentException("$label: uniform $name was not declared up front")

    /** Makes this program current. */
    public fun use(): Unit = gl.glUseProgram(id)

    override fun close(): Unit = gl.glDeleteProgram(id)
}
