package ua.lab4.gles.engine.render

import org.joml.Matrix4f
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.testing.RecordingGl

/** The cache sends each value once, NaN included (NaN != NaN must not mean "changed" every frame). */
class UniformCacheTest {
    private val gl = RecordingGl()
    private val cache = UniformCache(gl)

    @Test
    fun `a NaN vector is sent once, then not again until it changes`() {
        val v = Vector3f(Float.NaN, Float.NaN, 4f)
        repeat(5) { cache.vector3(1, v, 0) }
        assertEquals(1, gl.count("glUniform3f"))
        cache.vector3(1, v.set(0f, 0f, 4f), 0)
        assertEquals(2, gl.count("glUniform3f"))
    }

    @Test
    fun `a NaN scalar is sent once`() {
        repeat(5) { cache.scalar(1, Float.NaN, 0) }
        assertEquals(1, gl.count("glUniform1f"))
    }

    @Test
    fun `the first value is always sent, even one that equals the empty cache's filler`() {
        cache.matrix4(1, Matrix4f().scaling(Float.NaN), 0)
        assertEquals(1, gl.count("glUniformMatrix4fv"))
        cache.matrix4(1, Matrix4f().scaling(Float.NaN), 0)
        assertEquals(1, gl.count("glUniformMatrix4fv"))
        cache.vector3(1, Vector3f(Float.NaN), 1)
        cache.scalar(1, Float.NaN, 1)
        assertEquals(1, gl.count("glUniform3f"))
        assertEquals(1, gl.count("glUniform1f"))
    }
}
