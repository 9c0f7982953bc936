package ua.lab4.gles.desktop.screens

import com.google.gson.JsonElement
import com.google.gson.JsonObject
import com.google.gson.JsonPrimitive
import ua.lab4.gles.engine.scene.LabSnapshot
import ua.lab4.gles.engine.scene.LabSnapshotCodec

/**
 * A phone screen's `"snapshot"` object (PhoneScreen.save, the app's report shot) as the engine's
 * [LabSnapshotCodec.Source], so [LabSnapshotCodec.read] stays the one decoder of the lab's state. A value of the
 * wrong JSON type reads as absent (null), never as an exception: a string where numbers belong, an array holding
 * anything but numbers. Numbers pass through as floats (a huge one becomes infinite): bounding them is
 * [ua.lab4.gles.engine.scene.LightingLab.restore]'s job, which drops non-finite and out-of-range states.
 */
class SnapshotJson(private val json: JsonObject) : LabSnapshotCodec.Source {
    override fun string(key: String): String? = json.get(key)?.primitive()?.takeIf { it.isString }?.asString

    override fun float(key: String): Float? = json.get(key)?.primitive()?.takeIf { it.isNumber }?.asFloat

    override fun floats(key: String): FloatArray? {
        val array = json.get(key)?.takeIf { it.isJsonArray }?.asJsonArray ?: return null
        val numbers = array.map { it.primitive()?.takeIf { p -> p.isNumber } ?: return null }
        return FloatArray(numbers.size) { numbers[it].asFloat }
    }

    override fun boolean(key: String): Boolean? = json.get(key)?.primitive()?.takeIf { it.isBoolean }?.asBoolean

    private fun JsonElement.primitive(): JsonPrimitive? = if (isJsonPrimitive) asJsonPrimitive else null

    companion object {
        /** The snapshot under [key] of a screen's JSON, or null when there is none or it names no known mode. */
        fun read(screen: JsonObject, key: String = "snapshot"): LabSnapshot? {
            val saved = screen.get(key)?.takeIf { it.isJsonObject }?.asJsonObject ?: return null
            return LabSnapshotCodec.read(SnapshotJson(saved))
        }
    }
}
