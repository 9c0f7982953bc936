package ua.lab4.gles.engine.render

import org.joml.Matrix4f
import org.joml.Matrix4fc
import org.joml.Vector3fc
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.gl.Gl
import ua.lab4.gles.engine.gl.GlConstants
import ua.lab4.gles.engine.gl.Mesh
import ua.lab4.gles.engine.gl.ShaderProgram
import ua.lab4.gles.engine.gl.ShaderSource

/**
 * Draws the light source as one 15-pixel GL_POINTS vertex in a flat bright colour (point.vert + point.frag):
 * the model matrix is a translation to the light. GL thread only.
 */
class PointProgram(private val gl: Gl) : AutoCloseable {
    private val program = ShaderProgram(
        gl,
        ShaderSource.load("point.vert"),
        ShaderSource.load("point.frag"),
        mapOf("vPosition" to VertexLayout.POSITION_LOCATION),
        listOf("uModelMatrix", "uViewMatrix", "uProjMatrix", "vColor")
    )
    private val model = program.uniform("uModelMatrix")
    private val view = program.uniform("uViewMatrix")
    private val projection = program.uniform("uProjMatrix")
    private val color = program.uniform("vColor")
    private val point = Mesh(gl, floatArrayOf(0f, 0f, 0f, 0f, 1f, 0f), GlConstants.GL_POINTS)
    private val translation = Matrix4f()
    private val mat4 = FloatArray(16)

    /** Draws the point at [position] in [pointColor]. */
    fun draw(viewMatrix: Matrix4fc, projectionMatrix: Matrix4fc, position: Vector3fc, pointColor: Vector3fc) {
        program.use()
        gl.glUniformMatrix4fv(model, translation.translation(position).get(mat4), 0)
        gl.glUniformMatrix4fv(view, viewMatrix.get(mat4), 0)
        gl.glUniformMatrix4fv(projection, projectionMatrix.get(mat4), 0)
        gl.glUniform3f(color, pointColor.x(), pointColor.y(), pointColor.z())
        point.draw()
    }

    override fun close() {
        point.close()
        program.close()
    }
}
