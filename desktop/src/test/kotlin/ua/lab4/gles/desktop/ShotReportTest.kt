package ua.lab4.gles.desktop

import com.google.gson.JsonElement
import com.google.gson.JsonParser
import java.io.File
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.desktop.shots.ShotReport
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

class ShotReportTest {
    @TempDir
    lateinit var dir: File

    @Test
    fun `the JSON holds what was rendered, matrices column-major as uploaded`() {
        val lab = LightingLab().apply {
            resize(300, 600)
            select(Mode.PYRAMID)
            update(1.5)
        }
        val file = File(dir, "pyramid.json")
        ShotReport.write(file, lab, 1.5f)
        val json = JsonParser.parseString(file.readText()).asJsonObject
        for (key in listOf(
            "mode", "width", "height", "time", "view", "projection", "eye", "light", "lightColor", "surfaceColors",
            "ka", "kd", "ks", "shininess", "attenuation"
        )) {
            assertTrue(json.has(key), "missing $key")
        }
        assertEquals("PYRAMID", json["mode"].asString)
        assertEquals(600, json["height"].asInt)
        val view = json["view"].asJsonArray.map { it.asFloat }
        assertEquals(lab.view.get(FloatArray(16)).toList(), view)
        assertEquals(lab.view.m30(), view[12], "element 12 is the x translation: column-major")
        assertEquals(200f, json["shininess"].asFloat)
        assertEquals(3, json["surfaceColors"].asJsonArray.size())
        val lights = json["lights"].asJsonArray.map { it.asJsonObject }
        assertEquals(1, lights.size, "one light, as the scene starts")
        assertEquals(json["light"], lights[0]["position"], "light 1 is also the older key")
        assertEquals(json["lightHue"], lights[0]["hue"])
        assertEquals(json["intensity"], lights[0]["intensity"])
        assertEquals(json["lightColor"], lights[0]["color"])
        assertEquals(0, json["selectedLight"].asInt)
    }

    @Test
    fun `with two lights the JSON records each light's position, hue and intensity, and light 1's older keys`() {
        val lab = LightingLab().apply {
            resize(300, 600)
            select(Mode.DIFFUSE)
            setLightColor(0, Vector3f(1f, 1f, 0f), 1.5f)
            check(addLight())
            placeLight(Mode.DIFFUSE, 0.75f, 0.5f, -0.25f, 1)
            setLightColor(1, Vector3f(0f, 0.5f, 1f), 2f)
        }
        val file = File(dir, "diffuse.json")
        ShotReport.write(file, lab, 0f)
        val json = JsonParser.parseString(file.readText()).asJsonObject
        fun vec(e: JsonElement) = e.asJsonArray.map { it.asFloat }
        val lights = json["lights"].asJsonArray.map { it.asJsonObject }
        assertEquals(2, lights.size)
        assertEquals(listOf(0f, 0.8f, 0f), vec(lights[0]["position"]))
        assertEquals(listOf(1f, 1f, 0f), vec(lights[0]["hue"]))
        assertEquals(1.5f, lights[0]["intensity"].asFloat)
        assertEquals(listOf(0.75f, 0.5f, -0.25f), vec(lights[1]["position"]))
        assertEquals(listOf(0f, 0.5f, 1f), vec(lights[1]["hue"]))
        assertEquals(2f, lights[1]["intensity"].asFloat)
        assertEquals(listOf(0f, 1f, 2f), vec(lights[1]["color"]), "C = hue × I")
        assertEquals(1, json["selectedLight"].asInt, "the light added last is selected")
        assertEquals(vec(lights[0]["position"]), vec(json["light"]), "light 1 keeps the keys it had")
        assertEquals(listOf(1.5f, 1.5f, 0f), vec(json["lightColor"]))
        assertEquals(1.5f, json["intensity"].asFloat)
        assertTrue(
            json["variant"].asString.endsWith("+LIGHTS_2"),
            "the variant names its light count: ${json["variant"]}"
        )
    }
}
