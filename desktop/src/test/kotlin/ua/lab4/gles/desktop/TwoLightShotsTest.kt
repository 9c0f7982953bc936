package ua.lab4.gles.desktop

import com.google.gson.JsonObject
import com.google.gson.JsonParser
import java.io.File
import java.nio.file.Files
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.extension.ExtendWith
import ua.lab4.gles.desktop.gl.RgbaImage
import ua.lab4.gles.desktop.shots.renderShots
import ua.lab4.gles.engine.input.ScreenRay
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * `./lab4 shots --light2` as a user runs it (Diffuse, 180 × 400 on Mesa): light 2 lights the quad where light 1
 * does not reach, its marker is drawn in its own colour, and the JSON (with the probe) records both lights.
 */
@ExtendWith(NeedsHeadlessGl::class)
class TwoLightShotsTest {
    private val size = "${W}x$H"

    private fun shoot(vararg args: String): File = Files.createTempDirectory("two-lights").toFile().also { out ->
        renderShots(
            shotRequest("--out", out.path, "--size", size, "--mode", "diffuse", "--light", "-0.7,0.6,0", *args)
        )
    }

    /** Where world ([x], [y], [z]) is drawn in the Diffuse view of the shots' size (pixel, origin top-left). */
    private fun pixelOf(x: Float, y: Float, z: Float): Pair<Int, Int> {
        val lab = LightingLab().apply {
            resize(W, H)
            select(Mode.DIFFUSE)
        }
        val p = FloatArray(2)
        check(ScreenRay().project(lab.viewProjection, Vector3f(x, y, z), W, H, p))
        return p[0].toInt() to p[1].toInt()
    }

    private fun rgb(image: RgbaImage, at: Pair<Int, Int>) = (0..2).map { image.channel(at.first, at.second, it) }

    private fun json(file: File): JsonObject = JsonParser.parseString(file.readText()).asJsonObject

    @Test
    fun `light 2 brightens the quad under it, its marker is drawn in its colour, and the JSON has both lights`() {
        val one = RgbaImage.loadPng(File(shoot(), "diffuse.png"))
        val twoDir = shoot("--light2", "0.7,0.6,0", "--light2-color", "0.35,0.65,1")
        val two = RgbaImage.loadPng(File(twoDir, "diffuse.png"))
        val underLight2 = pixelOf(0.7f, 0f, 0.35f)
        val underLight1 = pixelOf(-0.7f, 0f, 0.35f)
        val (r1, g1, b1) = rgb(one, underLight2)
        val (r2, g2, b2) = rgb(two, underLight2)
        assertTrue(
            b2 >= b1 + 40 && g2 >= g1 + 20,
            "light 2 shines there: ${rgb(one, underLight2)} -> ${rgb(two, underLight2)}"
        )
        assertTrue(r2 >= r1, "adding a light takes nothing away: $r1 -> $r2")
        for (c in 0..2) assertTrue(rgb(two, underLight1)[c] >= rgb(one, underLight1)[c] - 1, "under light 1, $c")
        // The marker: light 2's point, in its hue at full brightness (0.35, 0.65, 1), where the quad is warm.
        val marker = pixelOf(0.7f, 0.6f, 0f)
        val drawn = rgb(two, marker)
        for ((c, want) in listOf(0.35, 0.65, 1.0).withIndex()) {
            assertEquals(want * 255, drawn[c].toDouble(), 30.0, "light 2's marker at $marker: $drawn")
        }
        assertTrue(rgb(one, marker).let { it[2] < it[0] }, "no blue marker with one light: ${rgb(one, marker)}")
        val lights = json(File(twoDir, "diffuse.json")).getAsJsonArray("lights").map { it.asJsonObject }
        assertEquals(2, lights.size)
        assertEquals(listOf(0.7f, 0.6f, 0f), lights[1].getAsJsonArray("position").map { it.asFloat })
        assertEquals(listOf(0.35f, 0.65f, 1f), lights[1].getAsJsonArray("hue").map { it.asFloat })
        assertEquals(1f, lights[1]["intensity"].asFloat, "light 1's I by default")
    }

    @Test
    fun `the probe's JSON has each light's terms, and the colour is their sum`() {
        val (x, y) = pixelOf(0.7f, 0f, 0.35f)
        val dir = shoot("--light2", "0.7,0.6,0", "--light2-intensity", "2", "--probe", "$x,$y")
        val probe = json(File(dir, "diffuse.json")).getAsJsonObject("probe")
        assertTrue(probe["hit"].asBoolean)
        val lights = probe.getAsJsonArray("lights").map { it.asJsonObject }
        assertEquals(2, lights.size)
        fun vec(o: JsonObject, key: String) = o.getAsJsonArray(key).map { it.asDouble }
        assertTrue(lights[1]["cosTheta"].asDouble > lights[0]["cosTheta"].asDouble, "light 2 is the one above")
        val sum = (0..2).map { c ->
            vec(probe, "ambient")[c] + lights.sumOf { vec(it, "diffuse")[c] + vec(it, "specular")[c] }
        }
        val color = vec(probe, "color")
        for (c in 0..2) assertEquals(sum[c], color[c], 1e-9, "channel $c")
        val rendered = vec(probe, "rendered")
        for (c in 0..2) assertEquals(color[c].coerceIn(0.0, 1.0), rendered[c], 3.0 / 255, "rendered channel $c")
    }

    private companion object {
        const val W = 180
        const val H = 400
    }
}
