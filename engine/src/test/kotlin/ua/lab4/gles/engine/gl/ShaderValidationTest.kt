package ua.lab4.gles.engine.gl

import java.io.File
import java.nio.file.Path
import java.util.concurrent.TimeUnit
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNotEquals
import org.junit.jupiter.api.DynamicTest
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.TestFactory
import org.junit.jupiter.api.extension.ExtendWith
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.lighting.ShadingRate

/**
 * Every shader file, in every variant the engine builds, through glslangValidator (the Khronos reference front end;
 * Debian package glslang-tools). The stage comes from the extension (.vert / .frag). Skipped where the validator is
 * missing, except under Maven ([NeedsGlslang]).
 */
@ExtendWith(NeedsGlslang::class)
class ShaderValidationTest {
    @TempDir
    lateinit var dir: Path

    private fun validate(source: ShaderSource, extension: String): Pair<Int, String> {
        val validator = NeedsGlslang.VALIDATOR
            ?: error("glslangValidator not found: install the Debian package glslang-tools (./lab4 setup)")
        val file = dir.resolve(
            "${source.name.substringBefore('.').filter {
                it.isLetterOrDigit()
            }}-${System.nanoTime()}.$extension"
        ).toFile()
        file.writeText(source.text)
        val process = ProcessBuilder(validator, file.path).redirectErrorStream(true).start()
        val output = process.inputStream.bufferedReader().readText()
        check(process.waitFor(60, TimeUnit.SECONDS)) { "glslangValidator timed out" }
        return process.exitValue() to output
    }

    /** Every (file, defines) the engine compiles. */
    private fun sources(): List<Pair<ShaderSource, String>> {
        val lit = LightingVariant.ALL_LIGHT_COUNTS.flatMap { v ->
            listOf(false, true).flatMap { high ->
                listOf(ShaderSource.load("phong.frag", v.defines(high)) to "frag") +
                    if (v.shading == ShadingRate.PER_VERTEX) {
                        listOf(ShaderSource.load("lit.vert", v.defines(high)) to "vert")
                    } else {
                        emptyList()
                    }
            }
        }
        val shipped = File(ShaderSource::class.java.getResource(ShaderSource.RESOURCE_DIR)!!.toURI()).list()!!.sorted()
        // lighting.glsl is no stage of its own: it is validated inside every lit shader that includes it.
        val stages = shipped.filter { it.endsWith(".vert") || it.endsWith(".frag") }
        val plain = stages.filter { it != "phong.frag" }.map { ShaderSource.load(it) to it.substringAfterLast('.') }
        return plain + lit
    }

    @TestFactory
    fun `every shader variant is valid GLSL ES`() = sources().map { (source, ext) ->
        DynamicTest.dynamicTest(source.name) {
            val (exit, output) = validate(source, ext)
            assertEquals(0, exit, "${source.name}:\n$output")
        }
    }

    @Test
    fun `the validator catches a broken shader`() {
        val broken = ShaderSource.fromText(
            "broken.frag",
            "#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vColour; }\n"
        )
        val (exit, output) = validate(broken, "frag")
        assertNotEquals(0, exit, output)
    }
}
