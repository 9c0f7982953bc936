package ua.lab4.gles.desktop

import java.io.File
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import picocli.CommandLine
import ua.lab4.gles.cli.Cli
import ua.lab4.gles.desktop.shots.ExtraLight
import ua.lab4.gles.desktop.shots.LightOptions
import ua.lab4.gles.desktop.shots.ShotsCommand
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.Coefficient
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingPreset
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate
import ua.lab4.gles.engine.scene.Mode

/** `./lab4 shots`' command line: read into the typed request, bad input one line on stderr with exit 2. */
class ShotsCommandTest {
    @Test
    fun `defaults are a portrait phone`() {
        val o = shotRequest()
        assertEquals(1080, o.width)
        assertEquals(2400, o.height)
        assertEquals(File("out/shots"), o.out)
    }

    @Test
    fun `every option is read`() {
        val o = shotRequest("--out", "x/y", "--size", "320x640", "--light", "0.5, 1.5,-0.25", "--time", "2.5")
        assertEquals(File("x/y"), o.out)
        assertEquals(320 to 640, o.width to o.height)
        assertEquals(Vector3f(0.5f, 1.5f, -0.25f), o.light)
        assertEquals(2.5f, o.time)
    }

    @Test
    fun `workbench options are read and applied over the mode's own values`() {
        val o = shotRequest(
            "--mode", "pyramid", "--preset", "all-three", "--ks", "0.6", "--shininess", "12", "--kq", "0",
            "--intensity", "1.5", "--light-color", "0,1,1", "--surface-color", "1, 1, 0", "--probe", "10,20"
        )
        assertEquals(Mode.PYRAMID, o.mode)
        assertEquals(10 to 20, o.probe)
        val defaults = LightingControls.of(Lighting.PYRAMID)
        val c = o.controls(defaults)
        assertEquals(listOf(0.5f, 0.3f, 0.6f), listOf(c.ka, c.kd, c.ks), "the preset, then --ks")
        assertEquals(12f, c.shininess)
        assertEquals(false, c.attenuationOn, "--kq 0 is no F(D)")
        assertEquals(Vector3f(0f, 1.5f, 1.5f), c.toLighting().lightColor)
        assertEquals(Vector3f(1f, 1f, 0f), c.surfaceColor)
        assertEquals(defaults, shotRequest().controls(defaults))
        val diffuse = LightingControls.of(Lighting.DIFFUSE)
        assertEquals(false, diffuse.specularOn)
        assertEquals(true, shotRequest("--ks", "0.5").controls(diffuse).specularOn, "--ks switches it on")
        assertEquals(true, shotRequest("--shininess", "50").controls(diffuse).specularOn, "--shininess too")
        assertEquals(Mode.NINE_CUBES, shotRequest("--mode", "NINE_CUBES").mode)
        assertEquals(Mode.NINE_CUBES, shotRequest("--mode", "cubes").mode)
        assertEquals(LightingPreset.DIFFUSE_AMBIENT, shotRequest("--preset", "Diffuse_Ambient").preset)
    }

    @Test
    fun `the model's options are read, each over the mode's own choice, and absent ones keep it`() {
        val o = shotRequest("--ambient", "outside", "--reflection", "Blinn", "--shading", "vertex")
        assertEquals(listOf(ReflectionModel.BLINN_PHONG, ShadingRate.PER_VERTEX, AmbientPlacement.OUTSIDE_F), o.options)
        val c = o.controls(LightingControls.of(Lighting.PYRAMID))
        assertEquals(
            listOf(AmbientPlacement.OUTSIDE_F, ReflectionModel.BLINN_PHONG, ShadingRate.PER_VERTEX),
            listOf(c.ambientPlacement, c.reflection, c.shading)
        )
        assertTrue(o.changesLighting)
        val inside = shotRequest("--ambient", "inside", "--reflection", "phong", "--shading", "fragment")
        val own = LightingControls.of(Lighting.PYRAMID)
        assertEquals(own, inside.controls(own), "the assignment's choices are every mode's own")
        val none = shotRequest()
        assertEquals(emptyList<Any>(), none.options)
    }

    @Test
    fun `lights 2-4 are read in order, each with its colour and intensity or the engine's own`() {
        val o = shotRequest(
            "--mode", "pyramid", "--light2", "1,1.5,-1", "--light2-color", "1, 0.5, 0", "--light2-intensity", "2",
            "--light3", "-1,1,1", "--light3-intensity", "0", "--light4", "0,2,0", "--light4-color", "0,0,1"
        )
        assertEquals(
            listOf(
                ExtraLight(Vector3f(1f, 1.5f, -1f), Vector3f(1f, 0.5f, 0f), 2f),
                ExtraLight(Vector3f(-1f, 1f, 1f), null, 0f),
                ExtraLight(Vector3f(0f, 2f, 0f), Vector3f(0f, 0f, 1f), null)
            ),
            o.lights
        )
        assertEquals(emptyList<ExtraLight>(), shotRequest().lights)
        assertEquals(1, shotRequest("--light2", "0,1,0").lights.size, "every mode: Nine Cubes keeps its one")
        assertFalse(LightOptions.addsLights(Mode.NINE_CUBES))
        assertTrue(Mode.entries.filter { it != Mode.NINE_CUBES }.all(LightOptions::addsLights))
    }

    @Test
    fun `a light out of order, a colour without its light or Nine Cubes with lights is one line naming the flag`() {
        val cases = mapOf(
            arrayOf("--light3", "0,1,0") to "--light3 needs --light2 first",
            arrayOf("--light2", "0,1,0", "--light4", "0,1,0") to "--light4 needs --light3 first",
            arrayOf("--light2-color", "1,0,0") to "--light2-color needs --light2 x,y,z",
            arrayOf("--light2", "0,1,0", "--light3-intensity", "1") to "--light3-intensity needs --light3 x,y,z",
            arrayOf("--light2", "0,1,0", "--light2-intensity", "5.5") to "wants a number 0-5, got 5.5",
            arrayOf("--light2", "0,1,0", "--light2-intensity", "9") to "--light2-intensity wants a number 0-5, got 9",
            arrayOf("--mode", "cubes", "--light2", "0,1,0") to "cubes has one light, the camera's"
        )
        for ((args, message) in cases) {
            val result = Cli.parseCaptured(ShotsCommand(), *args)
            assertEquals(Cli.BAD_ARGUMENT, result.exitCode, args.joinToString(" "))
            assertEquals(1, result.stderr.trimEnd().lines().size, result.stderr)
            assertTrue(result.stderr.contains(message), "${args.joinToString(" ")}: ${result.stderr}")
        }
    }

    @Test
    fun `each coefficient's option states the coefficient's own range`() {
        val spec = CommandLine(ShotsCommand()).commandSpec
        val flags = Coefficient.entries.map { it to "--" + it.name.lowercase() } +
            (Coefficient.INTENSITY to "--light2-intensity")
        for ((k, flag) in flags) {
            val text = spec.findOption(flag).description().joinToString(" ")
            val range = Regex("\\b${Regex.escape(k.range)}\\b")
            assertTrue(range.containsMatchIn(text), "$flag: \"$text\" lacks ${k.range}")
        }
    }

    @Test
    fun `--help is the usage on stdout with exit 0`() {
        val result = Cli.parseCaptured(ShotsCommand(), "--help")
        assertEquals(0, result.exitCode)
        assertTrue(result.stdout.startsWith("Usage: ./lab4 shots"), result.stdout)
        assertTrue(result.stdout.contains("--shininess=P"), result.stdout)
        for (n in 2..4) {
            for (flag in listOf("--light$n=x,y,z", "--light$n-color=r,g,b", "--light$n-intensity=I")) {
                assertTrue(result.stdout.contains(flag), "$flag in ${result.stdout}")
            }
        }
        assertEquals("", result.stderr)
    }

    @Test
    fun `bad input and values out of range are one line on stderr with exit 2`() {
        for (args in listOf(
            arrayOf("--size", "big"),
            arrayOf("--size", "0x100"),
            arrayOf("--light", "1,2"),
            arrayOf("--light", "1,NaN,2"),
            arrayOf("--time", "-1"),
            arrayOf("--time"),
            arrayOf("--frobnicate"),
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
            arrayOf("--ambient", "sideways"),
            arrayOf("--reflection", "cook-torrance"),
            arrayOf("--shading", "pixel"),
            arrayOf("--shading"),
            arrayOf("--size", "100x100", "--probe", "100,5"),
            arrayOf("--light2", "1,2"),
            arrayOf("--light2", "0,1,0", "--light2-color", "1,1,2"),
            arrayOf("--light2", "0,1,0", "--light2-intensity", "NaN"),
            arrayOf("--light2", "0,1,0", "--light2-intensity", "-1"),
            arrayOf("--light2", "0,1,0", "--light2-intensity"),
            arrayOf("--light4", "0,1,0"),
            arrayOf("--light3-color", "1,0,0"),
            arrayOf("--mode", "cubes", "--light2", "0,1,0")
        )) {
            val result = Cli.parseCaptured(ShotsCommand(), *args)
            val what = args.joinToString(" ")
            assertEquals(Cli.BAD_ARGUMENT, result.exitCode, what)
            assertEquals(1, result.stderr.trimEnd().lines().size, "$what: one line: ${result.stderr}")
            assertTrue(result.stderr.isNotBlank(), what)
            assertEquals("", result.stdout, what)
        }
    }

    @Test
    fun `a good command line runs`() {
        assertNull(Cli.parseCaptured(ShotsCommand(), "--mode", "diffuse", "--ka", "0.3").exitCode)
    }
}
