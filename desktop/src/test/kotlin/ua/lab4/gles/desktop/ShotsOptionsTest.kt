package ua.lab4.gles.desktop

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows

class ShotsOptionsTest {
    @Test
    fun `defaults are a portrait phone`() {
        val o = ShotsOptions.parse(emptyArray())
        assertEquals(1080, o.width)
        assertEquals(2400, o.height)
        assertEquals(File("out/shots"), o.out)
    }

    @Test
    fun `every option is read`() {
        val o = ShotsOptions.parse(
            arrayOf("--out", "x/y", "--size", "320x640", "--light", "0.5, 1.5,-0.25", "--time", "2.5")
        )
        assertEquals(File("x/y"), o.out)
        assertEquals(320 to 640, o.width to o.height)
        assertEquals(listOf(0.5f, 1.5f, -0.25f), o.light)
        assertEquals(2.5f, o.time)
    }

    @Test
    fun `bad input is a readable error`() {
        for (args in listOf(
            arrayOf("--size", "big"),
            arrayOf("--size", "0x100"),
            arrayOf("--light", "1,2"),
            arrayOf("--light", "1,NaN,2"),
            arrayOf("--time", "-1"),
            arrayOf("--time"),
            arrayOf("--frobnicate")
        )) {
            val e = assertThrows<IllegalArgumentException>(args.joinToString(" ")) { ShotsOptions.parse(args) }
            assertTrue(e.message!!.isNotBlank())
        }
    }

    @Test
    fun `workbench options are read and applied over the mode's own values`() {
        val o = ShotsOptions.parse(
            arrayOf(
                "--mode", "pyramid", "--preset", "all-three", "--ks", "0.6", "--shininess", "12", "--kq", "0",
                "--intensity", "1.5", "--light-color", "0,1,1", "--surface-color", "1, 1, 0", "--probe", "10,20"
            )
        )
        assertEquals(ua.lab4.gles.engine.scene.Mode.PYRAMID, o.mode)
        assertEquals(10 to 20, o.probe)
        val defaults = ua.lab4.gles.engine.lighting.LightingControls.of(ua.lab4.gles.engine.lighting.Lighting.PYRAMID)
        val c = o.controls(defaults)
        assertEquals(listOf(0.5f, 0.3f, 0.6f), listOf(c.ka, c.kd, c.ks), "the preset, then --ks")
        assertEquals(12f, c.shininess)
        assertEquals(false, c.attenuationOn, "--kq 0 is no F(D)")
        val l = c.toLighting()
        assertEquals(org.joml.Vector3f(0f, 1.5f, 1.5f), l.lightColor)
        assertEquals(org.joml.Vector3f(1f, 1f, 0f), c.surfaceColor)
        assertEquals(defaults, ShotsOptions.parse(emptyArray()).controls(defaults))
        val diffuse = ua.lab4.gles.engine.lighting.LightingControls.of(ua.lab4.gles.engine.lighting.Lighting.DIFFUSE)
        assertEquals(
            true,
            ShotsOptions.parse(arrayOf("--ks", "0.5")).controls(diffuse).specularOn,
            "--ks switches it on"
        )
        assertEquals(
            ua.lab4.gles.engine.scene.Mode.NINE_CUBES,
            ShotsOptions.parse(arrayOf("--mode", "NINE_CUBES")).mode
        )
        assertEquals(
            ua.lab4.gles.engine.lighting.LightingPreset.DIFFUSE_AMBIENT,
            ShotsOptions.parse(arrayOf("--preset", "Diffuse_Ambient")).preset
        )
    }

    @Test
    fun `a workbench value out of range is one clear line`() {
        for (args in listOf(
            arrayOf("--ka", "1.5"),
            arrayOf("--kd", "-0.1"),
            arrayOf("--ks", "x"),
            arrayOf("--shininess", "0.5"),
            arrayOf("--shininess", "1001"),
            arrayOf("--kq", "3"),
            arrayOf("--intensity", "NaN"),
            arrayOf("--light-color", "1,2,0"),
            arrayOf("--surface-color", "1,1"),
            arrayOf("--mode", "cube"),
            arrayOf("--preset", "nope"),
            arrayOf("--probe", "-1,4"),
            arrayOf("--size", "100x100", "--probe", "100,5")
        )) {
            val e = assertThrows<IllegalArgumentException>(args.joinToString(" ")) { ShotsOptions.parse(args) }
            assertEquals(1, e.message!!.lines().size, "one line: ${e.message}")
            assertTrue(e.message!!.startsWith("--"), e.message)
        }
    }
}
