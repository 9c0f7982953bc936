package ua.lab4.gles.desktop.screens

import com.google.gson.JsonElement
import com.google.gson.JsonObject
import com.google.gson.JsonParseException
import com.google.gson.JsonParser
import java.io.File
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * What a phone screen's JSON says — a composed screen's (PhoneScreen.save) or the app's own report shot, the same
 * shape (the engine's ScreenRecord): the mode, the GL view's rectangle, what the UI covers, the light point's size,
 * the Pyramid's time, the density and the lab's `"snapshot"` (read through the engine's LabSnapshotCodec,
 * [SnapshotJson]). The one reader of that JSON, for the screen composer ([composeScreens]) and the report: [read]
 * checks every value it uses and throws [Invalid] with one line for a file that does not parse or holds a wrong
 * type, a non-finite or an absurd number; what passes is bounded further by [LightingLab.restore]. [lab] rebuilds
 * that state on the CPU (no GL): the same view, scene and probe the frame was drawn with, for the probe's numbers,
 * the arrows' places and the table.
 */
class ScreenSpec private constructor(
    val mode: Mode,
    val time: Double,
    /** The GL view's rectangle in the screen: x, y, width, height (pixels). */
    val glRect: List<Int>,
    /** What the UI covers of the GL view at its right and bottom edges (pixels): the lab's `cover`. */
    val covered: List<Float>,
    /** The light point's size the GL view drew, pixels. */
    val lightPointPixels: Float,
    /** Pixels per dp of the screen. */
    val density: Float,
    val snapshot: LabSnapshot
) {
    val probing: Boolean get() = snapshot.probing

    /** A lab in this screen's state, sized as its GL view, at its time. */
    fun lab(): LightingLab {
        val lab = LightingLab()
        lab.resize(glRect[2], glRect[3])
        lab.cover(covered[0], covered[1])
        lab.restore(snapshot)
        lab.select(mode)
        lab.update(time)
        return lab
    }

    /** A JSON that cannot describe a screen; [message] is one line. */
    class Invalid(message: String) : IllegalArgumentException(message)

    companion object {
        /** The largest screen side (pixels) and time (seconds) a spec may name. */
        private const val MAX_PIXELS = 20_000
        private const val MAX_SECONDS = 1e6

        /** The spec in [file]; [Invalid] (one line naming the file) when it is not one. */
        fun read(file: File): ScreenSpec = try {
            parse(file.readText())
        } catch (e: Invalid) {
            throw Invalid("$file: ${e.message}")
        }

        /** The spec in [text]; [Invalid] with one line when it is not one. */
        fun parse(text: String): ScreenSpec {
            val root = try {
                JsonParser.parseString(text)
            } catch (e: JsonParseException) {
                throw Invalid("not JSON (${e.message?.lines()?.first()})")
            }
            if (!root.isJsonObject) throw Invalid("not a JSON object")
            val json = root.asJsonObject
            val name = json.string("mode")
            val mode = Mode.entries.firstOrNull { it.name == name } ?: throw Invalid("no known \"mode\" ($name)")
            val rect = json.numbers("glRect", 4).map { it.toInt() }
            if (rect[2] !in 1..MAX_PIXELS || rect[3] !in 1..MAX_PIXELS || rect.any { it !in 0..MAX_PIXELS }) {
                throw Invalid("\"glRect\" is not a rectangle on a screen: $rect")
            }
            val covered = json.numbers("covered", 2).map { it.toFloat() }
            val point = json.numbers("lightPointPixels", 1).single().toFloat()
            if (point !in 0f..MAX_PIXELS.toFloat()) throw Invalid("\"lightPointPixels\" out of range: $point")
            val time = json.numbers("time", 1).single()
            if (time !in 0.0..MAX_SECONDS) throw Invalid("\"time\" out of range: $time")
            val density = json.numbers("density", 1).single().toFloat()
            if (density !in 0.1f..20f) throw Invalid("\"density\" out of range: $density")
            val snapshot = SnapshotJson.read(json) ?: throw Invalid("no \"snapshot\" with a known mode")
            return ScreenSpec(mode, time, rect, covered, point, density, snapshot)
        }

        private fun JsonObject.string(key: String): String? =
            get(key)?.takeIf { it.isJsonPrimitive && it.asJsonPrimitive.isString }?.asString

        /** [key]'s [count] finite numbers (a bare number when [count] is 1, else an array). */
        private fun JsonObject.numbers(key: String, count: Int): List<Double> {
            val value = get(key) ?: throw Invalid("no \"$key\"")
            val items: List<JsonElement> = if (value.isJsonArray) value.asJsonArray.toList() else listOf(value)
            val numbers = items.map {
                if (it.isJsonPrimitive && it.asJsonPrimitive.isNumber) it.asDouble else Double.NaN
            }
            if (numbers.size != count || numbers.any { !it.isFinite() }) {
                throw Invalid("\"$key\" is not $count finite number${if (count > 1) "s" else ""}: $value")
            }
            return numbers
        }
    }
}
