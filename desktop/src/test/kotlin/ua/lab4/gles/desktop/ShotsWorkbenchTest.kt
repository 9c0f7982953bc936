package ua.lab4.gles.desktop

import com.google.gson.JsonObject
import com.google.gson.JsonParser
import java.io.File
import java.nio.file.Files
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.shots.renderShots
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.LightingVariant
import ua.lab4.gles.engine.testing.SeparateFormulas

/** `./lab4 shots` with workbench options, as a user runs it: one mode, a preset, values, the probe's JSON. */
@ExtendWith(NeedsHeadlessGl::class)
class ShotsWorkbenchTest {
    private fun json(file: File): JsonObject = JsonParser.parseString(file.readText()).asJsonObject
    private fun vec(
        o: JsonObject,
        key: String
    ) = o.getAsJsonArray(key).map { it.asDouble }.let { Vector3d(it[0], it[1], it[2]) }

    @Test
    fun `one mode with a preset, colours and a probe - the JSON says what was drawn and what the probe saw`() {
        val out = Files.createTempDirectory("shots-workbench").toFile()
        renderShots(
            shotRequest(
                "--out", out.path, "--size", "270x600", "--mode", "pyramid", "--preset", "all-three",
                "--light-color", "0,1,1", "--intensity", "1.5", "--probe", "140,300"
            )
        )
        assertEquals(listOf("pyramid.json", "pyramid.png"), out.list()!!.sorted(), "only that mode")
        val j = json(File(out, "pyramid.json"))
        assertEquals(listOf(0.5, 0.3, 0.2), listOf("ka", "kd", "ks").map { j.get(it).asDouble })
        assertEquals(200.0, j.get("shininess").asDouble)
        assertEquals(0.2, j.get("attenuationKq").asDouble, 1e-6)
        assertEquals(Vector3d(0.0, 1.5, 1.5), vec(j, "lightColor"))
        assertEquals(3, j.getAsJsonArray("surfaceColors").size())
        val p = j.getAsJsonObject("probe")
        assertTrue(p.get("hit").asBoolean, "the pixel shows the pyramid or the board")
        assertEquals(listOf(140, 300), p.getAsJsonArray("pixel").map { it.asInt })
        for (k in listOf("normal", "toLight", "reflected", "toEye")) assertEquals(1.0, vec(p, k).length(), 1e-9, k)
        // The numbers are LightingModel's for the recorded state.
        val lighting = Lighting(
            LightingVariant.FULL_PHONG_ATTENUATED,
            0.5f,
            0.3f,
            0.2f,
            200f,
            0.2f,
            Vector3f(0f, 1.5f, 1.5f)
        )
        val light = vec(j, "light")
        val eye = vec(j, "eye")
        val point = vec(p, "point")
        val normal = vec(p, "normal")
        val surfaces = j.getAsJsonArray("surfaceColors").map { c -> c.asJsonArray.map { it.asFloat } }
        val expectedColours = surfaces.map { (r, g, b) ->
            LightingModel.shade(lighting, point, normal, light, eye, Vector3f(r, g, b))
        }
        val color = vec(p, "color")
        assertTrue(expectedColours.any { it.distance(color) < 1e-6 }, "colour $color is the formula's for one surface")
        // JSON floats ("0.6") read back as doubles differ from the floats used (0.6f) in the 8th digit.
        assertEquals(SeparateFormulas.cosTheta(point, normal, light), p.get("cosTheta").asDouble, 1e-6)
        assertEquals(SeparateFormulas.cosAlpha(point, normal, light, eye), p.get("cosAlpha").asDouble, 1e-6)
        assertEquals(point.distance(light), p.get("distance").asDouble, 1e-6)
        assertEquals(LightingModel.attenuation(point.distance(light), 0.2), p.get("attenuation").asDouble, 1e-6)
        val sum = vec(p, "ambient").add(vec(p, "diffuse")).add(vec(p, "specular"))
        assertEquals(0.0, sum.distance(color), 1e-9)
        // What the framebuffer holds at that pixel is the colour, clamped (shipped mediump: within 2/255).
        val rendered = p.getAsJsonArray("rendered").map { it.asDouble }
        for (c in 0..2) {
            assertEquals(color[c].coerceIn(0.0, 1.0), rendered[c], 2.0 / 255 + 1e-9, "channel $c")
        }
    }

    @Test
    fun `a probe on the background says so`() {
        val out = Files.createTempDirectory("shots-background").toFile()
        renderShots(
            shotRequest("--out", out.path, "--size", "200x400", "--mode", "cubes", "--probe", "1,1")
        )
        val p = json(File(out, "cubes.json")).getAsJsonObject("probe")
        assertFalse(p.get("hit").asBoolean)
    }

    @Test
    fun `an out-of-range value exits with 2 and one line`() {
        val result = runMain("ua.lab4.gles.desktop.shots.ShotsMain", "--shininess", "5000")
        assertEquals(2, result.exitCode)
        assertEquals(listOf("--shininess wants a number 1-1000, got 5000"), result.stderr.trim().lines())
    }
}
