package ua.lab4.gles.engine.render

import org.joml.Matrix4f
import org.joml.Vector3f
import ua.lab4.gles.engine.geometry.MeshBuilder
import ua.lab4.gles.engine.gl.CompiledShader
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.gl.Mesh
import ua.lab4.gles.engine.gl.ShaderSource
import ua.lab4.gles.engine.lighting.LightSet
import ua.lab4.gles.engine.lighting.Lighting

/**
 * One full-screen quad drawn with the lit program of [lighting]'s variant (identity matrices, culling off): what the
 * same shader costs when it covers every pixel once, the benchmark's yardstick for a frame (its fillBoundRatio).
 * Builds its GL objects in the constructor, in the current context; [draw] allocates nothing; [close] deletes them.
 * GL thread only.
 */
public class FullScreenPass(private val gl: Gl, private val lighting: Lighting, highPrecision: Boolean = false) :
    AutoCloseable {
    private val vertex = CompiledShader(gl, GlConstants.GL_VERTEX_SHADER, ShaderSource.load("lit.vert"))
    private val program = LitProgram(gl, lighting.variant, highPrecision, vertex)
    private val quad =
        Mesh(gl, MeshBuilder().face(Vector3f(0f, 0f, 0f), Vector3f(1f, 0f, 0f), Vector3f(0f, 1f, 0f)).build())
    private val identity = Matrix4f()
    private val lights = LightSet().apply { set(0, Vector3f(0.3f, 0.4f, 0.6f), lighting.lightColor) }
    private val eye = Vector3f(0f, 0f, 1f)
    private val color = Vector3f(0.8f, 0.6f, 0.4f)

    /** Clears the target and covers it with the lit quad. */
    public fun draw() {
        gl.glClear(GlConstants.GL_COLOR_BUFFER_BIT or GlConstants.GL_DEPTH_BUFFER_BIT)
        gl.glDisable(GlConstants.GL_CULL_FACE)
        program.beginFrame(identity, identity, lighting, lights, eye)
        program.setObject(identity, color)
        quad.draw()
        gl.glEnable(GlConstants.GL_CULL_FACE)
    }

    override fun close() {
        quad.close()
        program.close()
        vertex.close()
    }
}
