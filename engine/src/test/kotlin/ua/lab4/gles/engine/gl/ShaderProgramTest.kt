package ua.lab4.gles.engine.gl

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows
import ua.lab4.gles.engine.geometry.VertexLayout
import ua.lab4.gles.engine.testing.RecordingGl

class ShaderProgramTest {
    private val vertex = ShaderSource.load("lit.vert")
    private val fragment = ShaderSource.load("phong.frag", listOf("USE_DIFFUSE"))

    @Test
    fun `defines go right after the version line`() {
        val lines = fragment.text.lines()
        assertTrue(lines[0].startsWith("#version 300 es"))
        assertEquals("#define USE_DIFFUSE", lines[1])
        assertEquals("phong.frag [USE_DIFFUSE]", fragment.name)
    }

    @Test
    fun `a compile failure names the file and carries the driver log`() {
        val gl = RecordingGl().apply { compileStatus = 0 }
        val e = assertThrows<GlException> { ShaderProgram(gl, vertex, fragment, VertexLayout.ATTRIBUTES, emptyList()) }
        assertTrue(e.message!!.contains("lit.vert did not compile"), e.message)
        assertTrue(e.message!!.contains("undeclared identifier"), e.message)
        assertEquals(1, gl.count("glDeleteShader"), "the failed shader is deleted")
    }

    @Test
    fun `a link failure deletes the program and says why`() {
        val gl = RecordingGl().apply { linkStatus = 0 }
        val e = assertThrows<GlException> { ShaderProgram(gl, vertex, fragment, VertexLayout.ATTRIBUTES, emptyList()) }
        assertTrue(e.message!!.contains("did not link: link error"), e.message)
        assertEquals(1, gl.count("glDeleteProgram"))
    }

    @Test
    fun `a uniform the code sets but the shader lacks fails at link time`() {
        val gl = RecordingGl().apply { uniformLocation = { if (it == "uKs") -1 else 3 } }
        val e = assertThrows<GlException> {
            ShaderProgram(gl, vertex, fragment, VertexLayout.ATTRIBUTES, listOf("uKa", "uKs"))
        }
        assertTrue(e.message!!.contains("uniform uKs"), e.message)
    }

    @Test
    fun `locations are looked up once and asking for an undeclared one is a bug`() {
        val gl = RecordingGl()
        val program = ShaderProgram(gl, vertex, fragment, VertexLayout.ATTRIBUTES, listOf("uKa", "vColor"))
        assertEquals(2, gl.count("glGetUniformLocation"))
        repeat(10) { program.uniform("uKa") }
        assertEquals(2, gl.count("glGetUniformLocation"))
        assertThrows<IllegalArgumentException> { program.uniform("uKd") }
    }

    @Test
    fun `a missing shader file is a clear error`() {
        val e = assertThrows<GlException> { ShaderSource.load("nope.frag") }
        assertTrue(e.message!!.contains("nope.frag"))
    }
}
